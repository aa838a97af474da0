#include "geometry/ovus_hits.h"

#include "geometry/polynomial_solver.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON: the least distance of a hit, and the least half chord that counts as crossing a
// sphere.
constexpr double kEpsilon = 1e-10;
// Small roots of the tube's quartic are divided out below this, and a root is on the lemon (not the
// apple of the same torus) when it lies on the near circle to within it.
constexpr double kRootTolerance = 1e-4;

// Both crossings of the sphere of radius^2 `radius2` about `center` by the ray o + s u (u unit), as
// POV-Ray finds them: only when the ray starts inside or heads towards the center.
bool sphereCrossings(const glm::dvec3& center, double radius2, const glm::dvec3& o, const glm::dvec3& u, double s[2]) {
    const glm::dvec3 toCenter = center - o;
    const double distance2 = glm::dot(toCenter, toCenter);
    const double closest = glm::dot(toCenter, u);
    if (distance2 >= radius2 && closest <= kEpsilon) return false;
    const double halfChord2 = radius2 - distance2 + closest * closest;
    if (halfChord2 <= kEpsilon) return false;
    const double halfChord = std::sqrt(halfChord2);
    s[0] = closest - halfChord, s[1] = closest + halfChord;
    return true;
}

}  // namespace

OvusLayout ovusLayout(const Ovus& ovus) {
    const double b = ovus.bottomRadius, t = ovus.topRadius;
    const double r = 2 * std::max(b, t);
    // The tube's circle (center (-h, v) across the axis, radius r) touches the bottom circle (center 0,
    // radius b) and the top one (center (0, b), radius t) from inside: h^2 + v^2 = (r - b)^2 and
    // h^2 + (v - b)^2 = (r - t)^2, whose difference is linear in v.
    const double v = (b * b + (r - b) * (r - b) - (r - t) * (r - t)) / (2 * b);
    const double h = std::sqrt(std::max(0.0, (r - b) * (r - b) - v * v));
    // The seams lie where the line from the tube's center through each sphere's center meets that sphere.
    return {r, h, v, -v * b / (r - b), b - (v - b) * t / (r - t)};
}

void ovusHits(const Ovus& ovus, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    const OvusLayout shape = ovusLayout(ovus);
    const double b = ovus.bottomRadius, t = ovus.topRadius;
    // Distances along the unit direction, as POV-Ray measures them, turned back into the ray's units.
    const double length = glm::length(ray.direction);
    const glm::dvec3 o = ray.origin, u = ray.direction / length;
    const auto add = [&](double s, const glm::dvec3& normal) {
        const double distance = s / length;
        if (s > kEpsilon && distance > lo && distance < hi) hits.push_back({distance, normal});
    };
    const glm::dvec3 topCenter(0, b, 0);
    // A ray crossing one sphere twice where it shows crosses nothing else.
    int shownSphereCrossings = 0;
    double bottom[2], top[2];
    const bool crossesBottom = sphereCrossings(glm::dvec3(0.0), b * b, o, u, bottom);
    if (crossesBottom)
        for (double s : bottom)
            if ((o + s * u).y < shape.bottomSeamY) ++shownSphereCrossings, add(s, (o + s * u) / b);
    if (shownSphereCrossings > 1) return;
    const bool crossesTop = sphereCrossings(topCenter, t * t, o, u, top);
    if (crossesTop)
        for (double s : top)
            if ((o + s * u).y > shape.topSeamY) ++shownSphereCrossings, add(s, (o + s * u - topCenter) / t);
    if (shownSphereCrossings > 1) return;

    // The spindle torus about the y axis through (0, tubeCenterY, 0): major radius h, minor r.
    const glm::dvec3 p = o - glm::dvec3(0, shape.tubeCenterY, 0);
    const double h2 = shape.tubeCenterOut * shape.tubeCenterOut, r2 = shape.tubeRadius * shape.tubeRadius;
    const double k1 = glm::dot(p, p) - h2 - r2, k2 = glm::dot(p, u);
    const double c[5] = {1.0, 4 * k2, 2 * (k1 + 2 * (k2 * k2 + h2 * u.y * u.y)), 4 * (k2 * k1 + 2 * h2 * p.y * u.y),
                         k1 * k1 + 4 * h2 * (p.y * p.y - r2)};
    PolynomialRoots roots;
    int count = solvePolynomial(4, c, false, kRootTolerance, roots);
    // Of the lemon's crossings the first found is kept unless it lies behind, and the last other one.
    double first = -1, second = -1;
    bool haveFirst = false, haveSecond = false;
    while (count--) {
        const double s = roots[count];
        const glm::dvec3 q = o + s * u;
        if (!(q.y > shape.bottomSeamY && q.y < shape.topSeamY)) continue;
        const double out = std::sqrt(q.x * q.x + q.z * q.z) + shape.tubeCenterOut, up = q.y - shape.tubeCenterY;
        if (std::abs(out * out + up * up - r2) >= kRootTolerance) continue;
        if (!haveFirst || first < 0) first = s, haveFirst = true;
        else second = s, haveSecond = true;
    }
    for (const auto& [have, s] : {std::pair{haveFirst, first}, std::pair{haveSecond, second}}) {
        if (!have) continue;
        const glm::dvec3 q = o + s * u;
        glm::dvec3 normal(q.x, q.y - shape.tubeCenterY, q.z);
        const double radial = std::sqrt(q.x * q.x + q.z * q.z);
        normal.x += normal.x * shape.tubeCenterOut / radial;
        normal.z += normal.z * shape.tubeCenterOut / radial;
        add(s, normal);
    }
}

bool ovusInside(const Ovus& ovus, const glm::dvec3& p) {
    const OvusLayout shape = ovusLayout(ovus);
    const double b = ovus.bottomRadius, t = ovus.topRadius;
    if (glm::dot(p, p) < b * b) return true;
    const glm::dvec3 fromTop = p - glm::dvec3(0, b, 0);
    if (glm::dot(fromTop, fromTop) < t * t) return true;
    if (!(p.y > shape.bottomSeamY && p.y < shape.topSeamY)) return false;
    const double out = std::sqrt(p.x * p.x + p.z * p.z) + shape.tubeCenterOut, up = p.y - shape.tubeCenterY;
    return out * out + up * up < shape.tubeRadius * shape.tubeRadius;
}

}  // namespace povtrace
