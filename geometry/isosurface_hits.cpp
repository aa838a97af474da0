#include "geometry/isosurface_hits.h"

#include "geometry/container.h"
#include "scene/function.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's BOUND_HUGE: no ray runs further inside a container.
constexpr double kBoundHuge = 2e10;

const FunctionContext& contextOf(const Isosurface& iso) {
    static const FunctionContext defaults;
    return iso.context ? *iso.context : defaults;
}

double valueAt(const Isosurface& iso, const glm::dvec3& p, const FunctionContext& context) {
    return (*iso.function)(p.x, p.y, p.z, context) - iso.threshold;
}

// One ray's search for crossings. `sign` turns the function's value around so that the crossing
// looked for next is always from positive to negative: -1 while the ray is inside the surface.
class CrossingSearch {
public:
    CrossingSearch(const Isosurface& iso, const Ray& ray)
        : iso_(iso), ray_(ray), context_(contextOf(iso)), speed_(glm::length(ray.direction)),
          maxGradient_(iso.adaptedGradient ? iso.adaptedGradient->value.load(std::memory_order_relaxed)
                                           : iso.maxGradient) {}

    ~CrossingSearch() {
        if (iso_.adaptedGradient) iso_.adaptedGradient->raise(maxGradient_);
    }

    double value(double t) const { return valueAt(iso_, ray_.at(t), context_); }
    bool inside(double t) const { return value(t) < 0; }
    double maxGradient() const { return maxGradient_; }

    // The first crossing after `from` and before `to` that max_gradient lets the halving find: the
    // far end of the first stretch shorter than the accuracy whose far end is past the surface.
    bool find(double from, double to, int& sign, double& crossing) {
        Sample a{from, sign * value(from)};
        // An open surface has no container faces to enter it by: starting inside, look for the exit.
        if (iso_.open && a.f < 0) {
            sign = -sign;
            a.f = -a.f;
        }
        const Sample b{to, sign * value(to)};
        if (iso_.evaluate && maxGradient_ > iso_.evaluate->x) maxGradient_ *= iso_.evaluate->z;
        sign_ = sign;
        const double span = to - from;
        return halve(a, b, maxGradient_ * speed_ * span, span, crossing);
    }

private:
    struct Sample {
        double t, f;
    };

    // `allowance`: how far the function may fall over the stretch at max_gradient. While the two
    // ends together stay above it, the stretch cannot hold a crossing.
    bool halve(const Sample& a, const Sample& b, double allowance, double span, double& crossing) {
        if (iso_.evaluate) {
            const double slope = std::abs(b.f - a.f) / (speed_ * span);
            if (maxGradient_ < slope * iso_.evaluate->y) {
                maxGradient_ = slope * iso_.evaluate->y * iso_.evaluate->y;
                allowance = maxGradient_ * speed_ * span;
            }
        }
        if (span < iso_.accuracy) {
            if (b.f >= 0) return false;
            crossing = b.t;
            return true;
        }
        if (a.f + b.f - allowance >= 0) return false;
        const double half = 0.5 * span;
        const Sample middle{a.t + half, sign_ * value(a.t + half)};
        return halve(a, middle, 0.5 * allowance, half, crossing) || halve(middle, b, 0.5 * allowance, half, crossing);
    }

    const Isosurface& iso_;
    const Ray& ray_;
    const FunctionContext& context_;
    double speed_;        // the direction's length: the gradient is per unit of distance, not of t
    double maxGradient_;  // this ray's: evaluate adapts it as the search goes
    int sign_ = 1;
};

// The outward normal: the function's gradient by forward differences a step of `accuracy` long.
glm::dvec3 gradientAt(const Isosurface& iso, const glm::dvec3& p) {
    const FunctionContext& context = contextOf(iso);
    const double here = valueAt(iso, p, context);
    glm::dvec3 g;
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 q = p;
        q[axis] += iso.accuracy;
        g[axis] = valueAt(iso, q, context) - here;
    }
    return g == glm::dvec3(0.0) ? glm::dvec3(1, 0, 0) : g;
}

}  // namespace

bool isosurfaceDrawable(const Isosurface& iso) { return iso.function && iso.function->supported(); }

void isosurfaceHits(const Isosurface& iso, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    ContainerSpan span;
    if (!containerSpan(iso.containedBy, ray, span)) return;
    CrossingSearch search(iso, ray);
    const double accuracy = iso.accuracy;
    // Near the surface a value this small counts as on it.
    const double onSurface = search.maxGradient() * accuracy * 4.0;
    // A ray that starts on the surface steps this far along before it looks.
    const double step = accuracy * 5.0;

    std::vector<LocalHit> found;  // POV-Ray's order: the container's faces first
    found.reserve(2);
    int traced = 0;
    int sign = 1;
    double from = std::max(span.entry, 0.0), to = span.exit;
    if (!iso.open) {
        if (from > accuracy) {
            // Entering the container where the function is inside: the cut face is the surface.
            if (search.inside(from)) {
                found.push_back({from, span.entryNormal});
                ++traced;
                sign = -sign;
            }
        } else {
            if (search.value(from) < onSurface) {
                from = step;
                if (search.inside(from)) sign = -1;
            }
            if (search.inside(to)) found.push_back({to, span.exitNormal});
        }
    }
    to = std::min(to, kBoundHuge);
    from = std::min(from, to);
    if (to - from < accuracy) return;  // not even the container faces of so thin a stretch
    if (from < accuracy && sign == 1 && std::abs(search.value(from)) < onSurface) {
        from = step;
        if (search.inside(from)) sign = -1;
    }
    for (; traced < iso.maxTrace; ++traced) {
        double crossing;
        if (!search.find(from, to, sign, crossing)) break;
        found.push_back({crossing, gradientAt(iso, ray.at(crossing))});
        from = crossing + step;
        if (to - from < accuracy) break;
        sign = -sign;
    }
    for (const LocalHit& hit : found)
        if (hit.distance > lo && hit.distance < hi) hits.push_back(hit);
}

bool isosurfaceInside(const Isosurface& iso, const glm::dvec3& p) {
    return containerInside(iso.containedBy, p) && valueAt(iso, p, contextOf(iso)) <= 0;
}

}  // namespace povtrace
