#include "geometry/blob_surface.h"

#include "geometry/bounds.h"
#include "geometry/per_thread.h"
#include "geometry/polynomial_solver.h"
#include "geometry/shape_hits.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's blob tolerances.
constexpr double kEpsilon = 1e-10;            // a discriminant or slope below it counts as zero
constexpr double kDepthTolerance = 1e-2;      // nearer crossings (and influences) are not counted
constexpr double kInsideTolerance = 1e-6;
constexpr double kSmallTolerance = 1e-3;      // intervals starting nearer than this start at 0
constexpr double kRootTolerance = 1e-11;      // a root this near zero is divided out
constexpr double kMaxDistance = 1e7;
constexpr double kHuge = 2e10;                // POV-Ray's BOUND_HUGE

using Kind = BlobElement::Kind;

BlobElement elementOf(const BlobComponent& component, Kind kind, const Transform& frame) {
    BlobElement e;
    e.kind = kind;
    e.frame = frame;
    e.radiusSquared = component.radius * component.radius;
    const double s = component.strength, r2 = e.radiusSquared;
    e.c[0] = s / (r2 * r2);
    e.c[1] = -(2.0 * s) / r2;
    e.c[2] = s;
    return e;
}

// Where an element starts and stops reaching the ray p + t d (d of unit length): [tMin, tMax] with
// the ends before minDistance moved to 0. Each shape's rules are POV-Ray's, odd corners included.
bool sphereReach(const glm::dvec3& center, double r2, const glm::dvec3& p, const glm::dvec3& d, double minDistance,
                 double& tMin, double& tMax) {
    const glm::dvec3 v = p - center;
    const double b = glm::dot(v, d);
    double disc = b * b - glm::dot(v, v) + r2;
    if (disc < kEpsilon) return false;
    disc = std::sqrt(disc);
    tMax = -b + disc;
    if (tMax < minDistance) tMax = 0.0;
    tMin = -b - disc;
    if (tMin < minDistance) tMin = 0.0;
    return tMax != tMin;
}

// A hemisphere on the side z <= 0 (base) or z >= 0 (apex) of its cut; q already moved to the cut.
bool hemisphereReach(bool apex, double r2, const glm::dvec3& q, const glm::dvec3& d, double scale, double minDistance,
                     double& tMin, double& tMax) {
    const double b = glm::dot(q, d);
    double disc = b * b - glm::dot(q, q) + r2;
    if (disc < kEpsilon) return false;
    disc = std::sqrt(disc);
    tMax = -b + disc;
    tMin = -b - disc;
    const double z1 = q.z + tMin * d.z, z2 = q.z + tMax * d.z;
    // "Inside" is the half beyond the cut, where the cylinder is.
    auto beyond = [apex](double z) { return apex ? z <= 0.0 : z >= 0.0; };
    if (beyond(z1) && beyond(z2)) return false;
    if (!beyond(z1) && !beyond(z2)) {
        tMin /= scale, tMax /= scale;
        return true;
    }
    const double t = -q.z / d.z;
    if (beyond(z1)) tMin = t < minDistance ? 0.0 : t;
    else tMax = t < minDistance ? 0.0 : t;
    tMin /= scale, tMax /= scale;
    return true;
}

bool cylinderReach(const BlobElement& e, const glm::dvec3& q, const glm::dvec3& d, double scale, double minDistance,
                   double& tMin, double& tMax) {
    tMin = kHuge, tMax = -kHuge;
    auto take = [&](double t) { tMin = std::min(tMin, t), tMax = std::max(tMax, t); };
    const double a = d.x * d.x + d.y * d.y;
    if (a > kEpsilon) {
        const double b = q.x * d.x + q.y * d.y;
        const double c = q.x * q.x + q.y * q.y - e.radiusSquared;
        double disc = b * b - a * c;
        if (disc > kEpsilon) {
            disc = std::sqrt(disc);
            for (const double t : {(-b + disc) / a, (-b - disc) / a}) {
                const double w = q.z + t * d.z;
                if (w >= 0.0 && w <= e.length) take(t);
            }
        }
    }
    if (std::abs(d.z) > kEpsilon) {
        for (const double t : {-q.z / d.z, (e.length - q.z) / d.z}) {
            const double u = q.x + t * d.x, v = q.y + t * d.y;
            if (u * u + v * v <= e.radiusSquared) take(t);
        }
    }
    tMin /= scale, tMax /= scale;
    if (tMin < minDistance) tMin = 0.0;
    if (tMax < minDistance) tMax = 0.0;
    return tMin < tMax;
}

bool elementReach(const BlobElement& e, const glm::dvec3& p, const glm::dvec3& d, double minDistance, double& tMin,
                  double& tMax) {
    if (e.kind == Kind::Sphere) return sphereReach(e.center, e.radiusSquared, p, d, minDistance, tMin, tMax);
    glm::dvec3 q = e.frame.inversePoint(p), dq = e.frame.inverseDirection(d);
    const double scale = glm::length(dq);
    dq /= scale;
    switch (e.kind) {
    case Kind::Ellipsoid:
        if (!sphereReach(e.center, e.radiusSquared, q, dq, -INFINITY, tMin, tMax)) return false;
        tMin /= scale, tMax /= scale;
        if (tMax < minDistance) tMax = 0.0;
        if (tMin < minDistance) tMin = 0.0;
        return tMax != tMin;
    case Kind::BaseHemisphere: return hemisphereReach(false, e.radiusSquared, q, dq, scale, minDistance, tMin, tMax);
    case Kind::ApexHemisphere:
        q.z -= e.length;
        return hemisphereReach(true, e.radiusSquared, q, dq, scale, minDistance, tMin, tMax);
    case Kind::Cylinder: return cylinderReach(e, q, dq, scale, minDistance, tMin, tMax);
    case Kind::Sphere: break;
    }
    return false;
}

// The element's field along p + t d as a quartic in t, highest power first.
// `d` is a unit direction scaled by `span`.
std::array<double, 5> elementQuartic(const BlobElement& e, const glm::dvec3& p, const glm::dvec3& d, double span) {
    double t0, t1, t2;
    if (e.kind == Kind::Sphere) {
        const glm::dvec3 v = p - e.center;
        t0 = glm::dot(v, v), t1 = glm::dot(v, d), t2 = span * span;
    } else {
        glm::dvec3 q = e.frame.inversePoint(p);
        const glm::dvec3 dq = e.frame.inverseDirection(d);
        if (e.kind == Kind::Ellipsoid) q -= e.center;
        if (e.kind == Kind::ApexHemisphere) q.z -= e.length;
        if (e.kind == Kind::Cylinder) {
            t0 = q.x * q.x + q.y * q.y, t1 = q.x * dq.x + q.y * dq.y, t2 = dq.x * dq.x + dq.y * dq.y;
        } else {
            t0 = glm::dot(q, q), t1 = glm::dot(q, dq), t2 = glm::dot(dq, dq);
        }
    }
    // c0 r^4 + c1 r^2 + c2 with r^2 = t2 t^2 + 2 t1 t + t0.
    const double c0 = e.c[0], c1 = e.c[1], c2 = e.c[2];
    return {c0 * t2 * t2, 4.0 * c0 * t1 * t2, 2.0 * c0 * (2.0 * t1 * t1 + t0 * t2) + c1 * t2,
            2.0 * t1 * (2.0 * c0 * t0 + c1), t0 * (c0 * t0 + c1) + c2};
}

// The squared distance that sets the element's field at p, or a negative value outside its reach;
// `radial` the vector it is the length of, in the blob's space up to the frame's normal transform.
double elementReachAt(const BlobElement& e, const glm::dvec3& p, glm::dvec3& radial, bool closed) {
    auto within = [&](double r2) { return closed ? r2 <= e.radiusSquared : r2 < e.radiusSquared; };
    if (e.kind == Kind::Sphere) {
        radial = p - e.center;
        const double r2 = glm::dot(radial, radial);
        return within(r2) ? r2 : -1.0;
    }
    glm::dvec3 q = e.frame.inversePoint(p);
    switch (e.kind) {
    case Kind::Ellipsoid: q -= e.center; break;
    case Kind::BaseHemisphere:
        if (q.z > 0.0) return -1.0;
        closed = true;  // the caps count their rim, as POV-Ray's
        break;
    case Kind::ApexHemisphere:
        q.z -= e.length;
        if (q.z < 0.0) return -1.0;
        closed = true;
        break;
    case Kind::Cylinder: {
        if (q.z < 0.0 || q.z > e.length) return -1.0;
        const double r2 = q.x * q.x + q.y * q.y;
        if (r2 > e.radiusSquared) return -1.0;
        radial = e.frame.normal({q.x, q.y, 0.0});
        return r2;
    }
    case Kind::Sphere: break;
    }
    const double r2 = glm::dot(q, q);
    if (!within(r2)) return -1.0;
    radial = e.frame.normal(q);
    return r2;
}

double elementFieldAt(const BlobElement& e, const glm::dvec3& p) {
    glm::dvec3 radial;
    const double r2 = elementReachAt(e, p, radial, false);
    return r2 < 0.0 ? 0.0 : r2 * (r2 * e.c[0] + e.c[1]) + e.c[2];
}

// The field's falling gradient at p (halved), as POV-Ray sums it; +x where it vanishes.
glm::dvec3 fieldNormal(const BlobField& field, const glm::dvec3& p) {
    glm::dvec3 normal(0.0);
    for (const BlobElement& e : field.elements) {
        glm::dvec3 radial;
        const double r2 = elementReachAt(e, p, radial, true);
        if (r2 >= 0.0) normal += (-2.0 * e.c[0] * r2 - e.c[1]) * radial;
    }
    const double length2 = glm::dot(normal, normal);
    return length2 == 0.0 ? glm::dvec3(1, 0, 0) : normal / std::sqrt(length2);
}

struct Influence {
    double bound;
    int element;
    bool entering;
};

// Keeps `list` sorted by bound as POV-Ray does: each end goes before the first bound not below it,
// the exit after its entry.
void insertInfluence(std::vector<Influence>& list, int element, double t0, double t1) {
    std::size_t k = 0;
    while (k < list.size() && t0 > list[k].bound) ++k;
    list.insert(list.begin() + std::ptrdiff_t(k), {t0, element, true});
    std::size_t j = k + 1;
    while (j < list.size() && t1 > list[j].bound) ++j;
    list.insert(list.begin() + std::ptrdiff_t(j), {t1, element, false});
}

// Whether the quartic can change sign on [from, from + width]: the signs of its Bernstein
// coefficients there.
bool mayCrossZeroBetween(const std::array<double, 5>& c, double from, double width) {
    const double l = from, w = width;
    // The quartic with t = from + width s, lowest power of s last.
    const double n0 = c[0] * w * w * w * w;
    const double n1 = (c[1] + 4.0 * c[0] * l) * w * w * w;
    const double n2 = (3.0 * l * (2.0 * c[0] * l + c[1]) + c[2]) * w * w;
    const double n3 = (2.0 * l * (2.0 * l * (c[0] * l + 0.75 * c[1]) + c[2]) + c[3]) * w;
    const double n4 = l * (l * (l * (c[0] * l + c[1]) + c[2]) + c[3]) + c[4];
    const double b[5] = {n4, n4 + 0.25 * n3, n4 + 0.50 * (n3 + n2 / 3.0), n4 + 0.50 * (1.5 * n3 + n2 + 0.5 * n1),
                         n4 + n3 + n2 + n1 + n0};
    const bool allAbove = std::all_of(b, b + 5, [](double v) { return v >= 0.0; });
    const bool allBelow = std::all_of(b, b + 5, [](double v) { return v <= 0.0; });
    return !allAbove && !allBelow;
}

// Whether the transformation only moves, turns and scales evenly (by `scale`, positive).
bool similarityScale(const Transform& t, double& scale) {
    const glm::dvec3 a(t.matrix[0]), b(t.matrix[1]), c(t.matrix[2]);
    scale = glm::length(a);
    const double tolerance = 1e-12 * scale * scale;
    return std::abs(glm::dot(b, b) - scale * scale) < tolerance && std::abs(glm::dot(c, c) - scale * scale) < tolerance &&
           std::abs(glm::dot(a, b)) < tolerance && std::abs(glm::dot(a, c)) < tolerance &&
           std::abs(glm::dot(b, c)) < tolerance && glm::dot(glm::cross(a, b), c) > 0;
}

const BlobField& fieldOf(const Blob& blob, BlobField& scratch) {
    if (blob.field) return *blob.field;
    scratch = blobField(blob);
    return scratch;
}

}  // namespace

BlobField blobField(const Blob& blob) {
    BlobField field;
    field.threshold = blob.threshold;
    for (const BlobComponent& component : blob.components) {
        if (component.kind == BlobComponent::Kind::Sphere) {
            // Moved, turned and evenly scaled, a sphere stays one, as in POV-Ray; otherwise it is an
            // ellipsoid about its centre in its own space.
            double scale = 1.0;
            if (component.transform.isIdentity() || similarityScale(component.transform, scale)) {
                BlobComponent moved = component;
                moved.radius *= scale;
                BlobElement e = elementOf(moved, Kind::Sphere, Transform{});
                e.center = component.transform.point(component.center);
                field.elements.push_back(e);
            } else {
                BlobElement e = elementOf(component, Kind::Ellipsoid, component.transform);
                e.center = component.center;
                field.elements.push_back(e);
            }
            continue;
        }
        const glm::dvec3 axis = component.end - component.center;
        const double length = glm::length(axis);
        const Transform frame = coordinateFrame(component.center, axis / length, 1.0, 1.0).then(component.transform);
        for (const Kind kind : {Kind::Cylinder, Kind::BaseHemisphere, Kind::ApexHemisphere}) {
            BlobElement e = elementOf(component, kind, frame);
            e.length = length;
            field.elements.push_back(e);
        }
    }
    return field;
}

double blobFieldValue(const BlobField& field, const glm::dvec3& p) {
    double value = 0.0;
    for (const BlobElement& e : field.elements) value += elementFieldAt(e, p);
    return value;
}

void blobHits(const Blob& blob, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    BlobField scratch;
    const BlobField& field = fieldOf(blob, scratch);
    const double length = glm::length(ray.direction);
    if (length == 0) return;
    glm::dvec3 p = ray.origin, d = ray.direction / length;

    std::vector<Influence>& influences = perThread<std::vector<Influence>>();
    influences.clear();
    for (int i = 0; i < int(field.elements.size()); ++i) {
        double t0, t1;
        if (elementReach(field.elements[i], p, d, kDepthTolerance, t0, t1)) insertInfluence(influences, i, t0, t1);
    }
    if (influences.empty()) return;

    // Solve near the influences: from the first, with the last at 1, against rounding far away.
    double start = influences.front().bound;
    if (start < kSmallTolerance) start = 0.0;
    double span = 0.0;
    for (Influence& in : influences) in.bound -= start, span = std::max(span, in.bound);
    p += start * d;
    if (span != 0) {
        d *= span;
        for (Influence& in : influences) in.bound /= span;
    } else {
        span = 1;
    }

    struct ElementTerms {};
    auto& elementTerms = perThread<std::vector<std::array<double, 5>>, ElementTerms>();
    elementTerms.resize(field.elements.size());
    std::array<double, 5> sum{0, 0, 0, 0, -field.threshold};
    int active = 0;
    for (std::size_t i = 0; i < influences.size(); ++i) {
        const Influence& in = influences[i];
        std::array<double, 5>& terms = elementTerms[in.element];
        if (in.entering) {
            ++active;
            terms = elementQuartic(field.elements[in.element], p, d, span);
            for (int j = 0; j < 5; ++j) sum[j] += terms[j];
        } else {
            for (int j = 0; j < 5; ++j) sum[j] -= terms[j];
            if (--active == 0) continue;
        }
        // Ends that coincide are crossed together.
        if (i + 1 < influences.size() && std::abs(in.bound - influences[i + 1].bound) < kEpsilon) continue;
        if (i + 1 >= influences.size()) continue;
        const double from = in.bound, to = influences[i + 1].bound;
        if (!mayCrossZeroBetween(sum, from, to - from)) continue;
        PolynomialRoots roots;
        const int count = solvePolynomial(4, sum.data(), blob.sturm, kRootTolerance, roots);
        for (int j = 0; j < count; ++j) {
            if (!(roots[j] >= from && roots[j] <= to)) continue;
            const double distance = (roots[j] * span + start) / length;
            if (!(distance > kDepthTolerance && distance < kMaxDistance)) continue;
            if (distance > lo && distance < hi) hits.push_back({distance, fieldNormal(field, ray.at(distance))});
        }
    }
}

bool blobInside(const Blob& blob, const glm::dvec3& p) {
    BlobField scratch;
    const BlobField& field = fieldOf(blob, scratch);
    return blobFieldValue(field, p) > field.threshold - kInsideTolerance;
}

}  // namespace povtrace
