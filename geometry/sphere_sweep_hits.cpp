#include "geometry/sphere_sweep_hits.h"

#include "geometry/polynomial_solver.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON (the least half chord and slope that count), MAX_DISTANCE (farther crossings are
// dropped) and ZERO_TOLERANCE (below it a linear segment's side is taken for the sphere at u).
constexpr double kEpsilon = 1e-10;
constexpr double kMaxDistance = 1e7;
constexpr double kZeroTolerance = 1e-4;

// The spline bases in the power form: coefficient k of u^k weighs modeling sphere m by basis[k][m].
constexpr double kCatmullRom[4][4] = {
    {0.0, 1.0, 0.0, 0.0}, {-0.5, 0.0, 0.5, 0.0}, {1.0, -2.5, 2.0, -0.5}, {-0.5, 1.5, -1.5, 0.5}};
constexpr double kBSpline[4][4] = {{1.0 / 6, 4.0 / 6, 1.0 / 6, 0.0},
                                   {-0.5, 0.0, 0.5, 0.0},
                                   {0.5, -1.0, 0.5, 0.0},
                                   {-1.0 / 6, 0.5, -0.5, 1.0 / 6}};

// A polynomial in u, lowest power first.
using Poly = std::vector<double>;

Poly multiply(const Poly& a, const Poly& b) {
    Poly product(a.size() + b.size() - 1, 0.0);
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j) product[i + j] += a[i] * b[j];
    return product;
}

Poly derivative(const Poly& a) {
    Poly d(std::max<std::size_t>(a.size(), 2) - 1, 0.0);
    for (std::size_t k = 1; k < a.size(); ++k) d[k - 1] = double(k) * a[k];
    return d;
}

Poly combine(const Poly& a, double wa, const Poly& b, double wb) {
    Poly sum(std::max(a.size(), b.size()), 0.0);
    for (std::size_t k = 0; k < a.size(); ++k) sum[k] += wa * a[k];
    for (std::size_t k = 0; k < b.size(); ++k) sum[k] += wb * b[k];
    return sum;
}

double evaluate(const Poly& a, double u) {
    double value = 0;
    for (std::size_t k = a.size(); k-- > 0;) value = value * u + a[k];
    return value;
}

// Whether the polynomial may vanish in (0, 1): not when its Bernstein coefficients on [0, 1] all have
// one sign (the curve lies in their convex hull). POV-Ray skips the solver then.
bool mayHaveRootInUnitInterval(const Poly& a) {
    const int n = int(a.size()) - 1;
    std::vector<double> binomial(n + 1, 1.0);  // C(n, k)
    for (int k = 1; k <= n; ++k) binomial[k] = binomial[k - 1] * (n - k + 1) / k;
    bool nonNegative = true, nonPositive = true;
    for (int j = 0; j <= n; ++j) {
        double b = 0, cjk = 1;  // C(j, k)
        for (int k = 0; k <= j; ++k) {
            b += cjk / binomial[k] * a[k];
            cjk = cjk * (j - k) / (k + 1);
        }
        nonNegative = nonNegative && b >= 0;
        nonPositive = nonPositive && b <= 0;
        if (!nonNegative && !nonPositive) return true;
    }
    return false;
}

// The roots in [0, 1], by POV-Ray's solver (Sturm sequences above degree 2).
std::vector<double> unitRoots(const Poly& a, bool screen) {
    std::vector<double> roots;
    if (screen && !mayHaveRootInUnitInterval(a)) return roots;
    const int degree = int(a.size()) - 1;
    double c[kMaxPolynomialDegree + 1];
    for (int k = 0; k <= degree; ++k) c[k] = a[degree - k];
    PolynomialRoots found;
    const int count = solvePolynomial(degree, c, true, 1e-10, found);
    for (int i = 0; i < count; ++i)
        if (found[i] >= 0.0 && found[i] <= 1.0) roots.push_back(found[i]);
    return roots;
}

struct Crossing {
    double s;  // along the unit direction
    glm::dvec3 normal;
};

// Both crossings of a sphere by the ray o + s u, as POV-Ray finds them: only when the ray starts
// inside or heads towards the centre, and not when it grazes.
bool sphereCrossings(const glm::dvec3& center, double radius, const glm::dvec3& o, const glm::dvec3& u,
                     std::vector<Crossing>& out) {
    const glm::dvec3 toCenter = center - o;
    const double distance2 = glm::dot(toCenter, toCenter), radius2 = radius * radius;
    const double closest = glm::dot(toCenter, u);
    if (distance2 >= radius2 && closest < kEpsilon) return false;
    const double halfChord2 = radius2 - distance2 + closest * closest;
    if (halfChord2 <= kEpsilon) return false;
    const double halfChord = std::sqrt(halfChord2);
    for (double s : {closest - halfChord, closest + halfChord}) out.push_back({s, (o + s * u - center) / radius});
    return true;
}

struct SegmentPolys {
    Poly center[3], radius;
};

SegmentPolys polysOf(const SweepSegment& segment) {
    SegmentPolys polys;
    for (int axis = 0; axis < 3; ++axis)
        for (int k = 0; k < segment.terms; ++k) polys.center[axis].push_back(segment.center[k][axis]);
    polys.radius.assign(segment.radius.begin(), segment.radius.begin() + segment.terms);
    return polys;
}

glm::dvec3 centerAt(const SegmentPolys& polys, double u) {
    return {evaluate(polys.center[0], u), evaluate(polys.center[1], u), evaluate(polys.center[2], u)};
}

// |centre(u) - p|^2 - radius(u)^2: negative where p is inside the sphere at u.
Poly insideSphereAt(const SegmentPolys& polys, const glm::dvec3& p) {
    Poly q = multiply(polys.radius, polys.radius);
    for (double& c : q) c = -c;
    for (int axis = 0; axis < 3; ++axis) {
        const Poly offset = combine(polys.center[axis], 1.0, Poly{p[axis]}, -1.0);
        q = combine(q, 1.0, multiply(offset, offset), 1.0);
    }
    return q;
}

void segmentCrossings(const SweepSegment& segment, const glm::dvec3& o, const glm::dvec3& u,
                      std::vector<Crossing>& out) {
    const SegmentPolys polys = polysOf(segment);
    // The closing discs: where the envelope leaves the end sphere, the plane
    // (x - centre) . centre' + radius radius' = 0, within that sphere.
    for (int end = 0; end < 2; ++end) {
        const double at = end;
        const glm::dvec3 c = centerAt(polys, at);
        const glm::dvec3 dc(evaluate(derivative(polys.center[0]), at), evaluate(derivative(polys.center[1]), at),
                            evaluate(derivative(polys.center[2]), at));
        const double r = evaluate(polys.radius, at), dr = evaluate(derivative(polys.radius), at);
        const double slope = glm::dot(u, dc);
        if (std::abs(slope) <= kEpsilon) continue;
        const double s = -(glm::dot(o - c, dc) + r * dr) / slope;
        if (!(s > -kMaxDistance && s < kMaxDistance)) continue;
        const glm::dvec3 x = o + s * u;
        if (glm::dot(x - c, x - c) < r * r) out.push_back({s, (end == 0 ? -1.0 : 1.0) * glm::normalize(dc)});
    }
    // The side. Along the ray the sphere at u is s^2 + p(u) s + q(u) = 0; on the envelope also
    // p'(u) s + q'(u) = 0, and eliminating s leaves q'^2 - p p' q' + q p'^2 = 0.
    Poly p(1, 0.0);
    for (int axis = 0; axis < 3; ++axis)
        p = combine(p, 1.0, combine(polys.center[axis], 1.0, Poly{o[axis]}, -1.0), -2 * u[axis]);
    const Poly q = insideSphereAt(polys, o);
    const Poly dp = derivative(p), dq = derivative(q);
    const Poly envelope = combine(combine(multiply(dq, dq), 1.0, multiply(multiply(p, dp), dq), -1.0), 1.0,
                                  multiply(q, multiply(dp, dp)), 1.0);
    const bool linear = segment.terms == 2;
    for (double root : unitRoots(envelope, !linear)) {
        const double slope = evaluate(dp, root);
        // A linear segment's side is found directly unless the ray runs along its axis; on splines
        // POV-Ray always takes both crossings of the sphere at u.
        if (linear && std::abs(slope) > kZeroTolerance) {
            const double s = -evaluate(dq, root) / slope;
            if (s > -kMaxDistance && s < kMaxDistance)
                out.push_back({s, glm::normalize(o + s * u - centerAt(polys, root))});
            continue;
        }
        sphereCrossings(centerAt(polys, root), evaluate(polys.radius, root), o, u, out);
    }
}

}  // namespace

std::vector<SweepSegment> sweepSegments(const SphereSweep& sweep) {
    std::vector<SweepSegment> segments;
    const auto& spheres = sweep.spheres;
    if (sweep.kind == SweepKind::Linear) {
        for (std::size_t i = 0; i + 1 < spheres.size(); ++i) {
            SweepSegment segment;
            segment.terms = 2;
            segment.center[0] = spheres[i].center, segment.radius[0] = spheres[i].radius;
            segment.center[1] = spheres[i + 1].center - spheres[i].center;
            segment.radius[1] = spheres[i + 1].radius - spheres[i].radius;
            segments.push_back(segment);
        }
        return segments;
    }
    const auto& basis = sweep.kind == SweepKind::BSpline ? kBSpline : kCatmullRom;
    for (std::size_t i = 0; i + 3 < spheres.size(); ++i) {
        SweepSegment segment;
        segment.terms = 4;
        for (int k = 0; k < 4; ++k)
            for (int m = 0; m < 4; ++m) {
                segment.center[k] += basis[k][m] * spheres[i + m].center;
                segment.radius[k] += basis[k][m] * spheres[i + m].radius;
            }
        segments.push_back(segment);
    }
    return segments;
}

void sphereSweepHits(const SphereSweep& sweep, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    const std::vector<SweepSegment> segments = sweepSegments(sweep);
    if (segments.empty()) return;
    const double length = glm::length(ray.direction);
    const glm::dvec3 o = ray.origin, u = ray.direction / length;
    std::vector<Crossing> crossings;
    // The spheres at the joints: each segment's first and the last one's end.
    const auto joint = [&](const SweepSegment& segment, double at) {
        const SegmentPolys polys = polysOf(segment);
        std::vector<Crossing> two;
        if (sphereCrossings(centerAt(polys, at), evaluate(polys.radius, at), o, u, two))
            for (const Crossing& c : two)
                if (c.s > -kMaxDistance && c.s < kMaxDistance) crossings.push_back(c);
    };
    for (const SweepSegment& segment : segments) joint(segment, 0.0);
    joint(segments.back(), 1.0);
    for (const SweepSegment& segment : segments) segmentCrossings(segment, o, u, crossings);
    if (crossings.empty()) return;
    std::sort(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) { return a.s < b.s; });
    // The union of the parts: the first and last crossings stand; between them a crossing into a part
    // counts only from outside every part, one out of a part only into the open.
    std::vector<Crossing> surface{crossings.front()};
    int depth = 1;
    for (std::size_t i = 1; i + 1 < crossings.size(); ++i) {
        const bool entering = glm::dot(crossings[i].normal, u) < 0.0;
        const bool keep = entering ? depth == 0 : depth == 1;
        depth += entering ? 1 : -1;
        if (keep) surface.push_back(crossings[i]);
    }
    if (crossings.size() > 1) surface.push_back(crossings.back());
    for (const Crossing& c : surface) {
        const double distance = c.s / length;
        if (distance > sweep.tolerance && distance > lo && distance < hi) hits.push_back({distance, c.normal});
    }
}

bool sphereSweepInside(const SphereSweep& sweep, const glm::dvec3& p) {
    // POV-Ray's test: the point is on the sphere of some u in [0, 1] of some segment.
    for (const SweepSegment& segment : sweepSegments(sweep))
        if (!unitRoots(insideSphereAt(polysOf(segment), p), segment.terms != 2).empty()) return true;
    return false;
}

}  // namespace povtrace
