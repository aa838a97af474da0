#include "geometry/revolution_shell.h"

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON: the smallest direction component, radius and distance that count.
constexpr double kEpsilon = 1e-10;

}  // namespace

bool crossesShell(const RevolutionShell& shell, const glm::dvec3& p, const glm::dvec3& d) {
    // Squared distance from the axis along the line: a k^2 + 2 b k + c.
    const double a = d.x * d.x + d.z * d.z, b = p.x * d.x + p.z * d.z, c = p.x * p.x + p.z * p.z;
    double crossings[6];
    int n = 0;
    if (d.y < -kEpsilon || d.y > kEpsilon) {
        // The top ring first, then the bottom one.
        for (const double h : {shell.high, shell.low}) {
            const double k = (h - p.y) / d.y;
            const double r = k * (a * k + 2.0 * b) + c;
            if (r >= shell.innerRadius && r <= shell.outerRadius) crossings[n++] = k;
        }
    }
    for (const double radius : {shell.innerRadius, shell.outerRadius}) {
        if (radius <= kEpsilon) continue;
        const double discriminant = b * b - a * (c - radius);
        if (discriminant <= 0.0) continue;
        const double s = std::sqrt(discriminant);
        for (const double k : {(-b + s) / a, (-b - s) / a}) {
            const double h = p.y + k * d.y;
            if (h >= shell.low && h <= shell.high) crossings[n++] = k;
        }
    }
    if (n == 0) return false;
    if (n != 2 && n != 4) return true;  // no telling where the line enters and leaves: take it as inside
    return *std::max_element(crossings, crossings + n) > kEpsilon;
}

}  // namespace povtrace
