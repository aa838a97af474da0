// Patterns of distance and angle: gradient, boxed, cylindrical, spherical, planar, onion, radial,
// leopard and quilted, as POV-Ray 3.7 computes them.

#include "texture/pattern_functions.h"
#include "texture/waveforms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// 1 at distance 0, falling to 0 at distance 1 and beyond (and 1 again for negative distances, which
// only rounding could give): POV-Ray's CLIP_DENSITY.
double fallOff(double distance) {
    if (distance < 0.0) return 1.0;
    if (distance > 1.0) return 0.0;
    return 1.0 - distance;
}

double length(const glm::dvec3& p) { return std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z); }

}  // namespace

double quiltCubic(double t, double c0, double c1) {
    const double it = 1.0 - t;
    const double tSquared = t * t;
    return (t * tSquared + 3.0 * t * (it * it) * c0 + 3.0 * tSquared * it * c1) * 1.154700538;
}

double gradientPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    const glm::dvec3& d = pattern.parameters->gradient;
    const double value = p.x * d.x + p.y * d.y + p.z * d.z;
    return value > 1.0 ? std::fmod(value, 1.0) : value;
}

double boxedPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) {
    return fallOff(std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z))));
}

double cylindricalPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) {
    return fallOff(std::sqrt(p.x * p.x + p.z * p.z));
}

double sphericalPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) { return fallOff(length(p)); }

double planarPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) { return fallOff(std::fabs(p.y)); }

// Concentric spheres, a ramp from 0 to 1 every unit.
double onionPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) { return std::fmod(length(p), 1.0); }

// The angle around y, from 0 to 1, starting at -z; 0.25 on the axis itself.
double radialPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) {
    if (std::fabs(p.x) < 0.001 && std::fabs(p.z) < 0.001) return 0.25;
    return 0.25 + (std::atan2(p.x, p.z) + M_PI) / kTwoPi;
}

double leopardPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) {
    const double sum = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0;
    return sum * sum;
}

// Each unit cube's offset from its centre, shortened along a cubic curve: soft cushions.
double quiltedPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    glm::dvec3 v{p.x - povFloor(p.x) - 0.5, p.y - povFloor(p.y) - 0.5, p.z - povFloor(p.z) - 0.5};
    const double t = quiltCubic(length(v), pattern.parameters->control0, pattern.parameters->control1);
    v *= t;
    return (std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z)) / 3.0;
}

}  // namespace povtrace
