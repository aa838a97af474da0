#include "geometry/corner_weights.h"

namespace povtrace {

namespace {
constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
}

// With Q where the line from A through the point meets BC: Q = A + r (M - A) = B + s (C - B), three
// equations in r and s, solved from the first pair of them that is not degenerate; then t is
// (M - A) / (Q - A) along the first axis on which Q - A is not too short.
double fractionTowardsOppositeSide(const glm::dvec3& m, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 toPoint = m - a, cb = b - c, ab = b - a;
    const double xy = toPoint.x * cb.y - toPoint.y * cb.x;
    const double xz = toPoint.x * cb.z - toPoint.z * cb.x;
    const double yz = toPoint.y * cb.z - toPoint.z * cb.y;
    double s;
    if (xy * xy >= kEpsilon) s = (toPoint.x * ab.y - toPoint.y * ab.x) / xy;
    else if (xz * xz >= kEpsilon) s = (toPoint.x * ab.z - toPoint.z * ab.x) / xz;
    else if (yz * yz >= kEpsilon) s = (toPoint.y * ab.z - toPoint.z * ab.y) / yz;
    else return 0.0;
    const glm::dvec3 q = b + s * (c - b);
    const glm::dvec3 aq = q - a;
    if (aq.x * aq.x >= kEpsilon) return toPoint.x / aq.x;
    if (aq.y * aq.y >= kEpsilon) return toPoint.y / aq.y;
    if (aq.z * aq.z >= kEpsilon) return toPoint.z / aq.z;
    return 0.0;
}

std::array<float, 3> cornerWeights(const glm::dvec3& point, const glm::dvec3& p1, const glm::dvec3& p2,
                                   const glm::dvec3& p3) {
    // Rounded where POV-Ray's float variables round them.
    auto weight = [](double t) { return float(1.0 - double(float(t))); };
    const float w1 = weight(fractionTowardsOppositeSide(point, p1, p2, p3));
    const float w2 = weight(fractionTowardsOppositeSide(point, p2, p3, p1));
    const float w3 = weight(fractionTowardsOppositeSide(point, p3, p1, p2));
    const float scale = float(1.0 / double(w1 + w2 + w3));
    return {w1 * scale, w2 * scale, w3 * scale};
}

}  // namespace povtrace
