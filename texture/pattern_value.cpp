#include "texture/pattern_value.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON: points on the edge between two tiles go to the tile above.
constexpr double kEpsilon = 1e-10;

double checker(const glm::dvec3& p) {
    const int sum = int(std::floor(p.x + kEpsilon) + std::floor(p.y + kEpsilon) + std::floor(p.z + kEpsilon));
    return (sum & 1) ? 1.0 : 0.0;
}

double gradient(const glm::dvec3& p, const glm::dvec3& direction) {
    const double value = glm::dot(p, direction);
    return value > 1.0 ? std::fmod(value, 1.0) : value;
}

// The fraction of x in [0, 1), as POV-Ray's brick takes it: truncated, then lifted when negative.
double brickFraction(double x) {
    double f = x - double(int(x));
    if (f < 0.0) f += 1.0;
    return f;
}

// 0 in the mortar, 1 in a brick. Courses alternate, each offset by half a brick.
double brick(const glm::dvec3& p, const BrickParameters& parameters) {
    const double mortar = parameters.mortar - 2.0 * kEpsilon;
    const double fudge = kEpsilon + mortar;
    const glm::dvec3 q = p + fudge;
    const glm::dvec3& size = parameters.size;
    const glm::dvec3 mortarShare = mortar / size;

    if (brickFraction(q.y / size.y) <= mortarShare.y) return 0.0;  // between courses
    const bool evenCourse = brickFraction(q.y / size.y * 0.5) <= 0.5;
    const double offset = evenCourse ? 0.0 : 0.5;
    if (brickFraction(q.x / size.x + offset) <= mortarShare.x) return 0.0;        // brick ends
    if (brickFraction(q.z / size.z + (0.5 - offset)) <= mortarShare.z) return 0.0;  // across the wall
    return 1.0;
}

// 0, 1 or 2: three interlocking hexagon colours in the x-z plane.
double hexagon(const glm::dvec3& p) {
    constexpr double xFactor = 0.5;          // each triangle split in half for the grid
    constexpr double zFactor = 0.866025404;  // sqrt(3)/2, as POV-Ray writes it
    const double x = std::fabs(p.x);
    // z < 0 is moved by the grid's height rather than mirrored.
    const double z = p.z < 0.0 ? 5.196152424 - std::fabs(p.z) : p.z;
    double xs = x / xFactor, zs = z / zFactor;
    xs -= std::floor(xs / 6.0) * 6.0;
    zs -= std::floor(zs / 6.0) * 6.0;
    const int xm = int(std::floor(xs)) % 6;
    const int zm = int(std::floor(zs)) % 6;
    // Blocks in columns 0, 5 and 2, 3 take one colour each; columns 1 and 4 are split diagonally.
    static constexpr int straight05[6] = {0, 1, 1, 2, 2, 0};
    static constexpr int straight23[6] = {2, 2, 0, 0, 1, 1};
    static constexpr int below[6] = {0, 2, 1, 0, 2, 1};
    static constexpr int above[6] = {2, 1, 0, 2, 1, 0};
    switch (xm) {
    case 0: case 5: return straight05[zm];
    case 2: case 3: return straight23[zm];
    default: {
        double xl = xs - xm;
        const double zl = zs - zm;
        if ((xm + zm) % 2 == 1) xl = 1.0 - xl;
        if (xl == 0.0) xl = 0.0001;
        return (zl / xl) < 1.0 ? below[zm] : above[zm];
    }
    }
}

double triangleWave(double value) {
    const double offset = value - std::floor(value);
    return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

bool evaluable(PatternKind kind) {
    switch (kind) {
    case PatternKind::None: case PatternKind::Plain: case PatternKind::Checker: case PatternKind::Gradient:
    case PatternKind::Brick: case PatternKind::Hexagon: case PatternKind::ImageMap:
        return true;
    default: return false;
    }
}

}  // namespace

const char* patternName(PatternKind kind) {
    static constexpr const char* names[] = {
        "none", "plain", "agate", "aoi", "average", "boxed", "bozo", "brick", "bumps", "cells", "checker",
        "crackle", "cubic", "cylindrical", "density_file", "dents", "facets", "function", "gradient", "granite",
        "hexagon", "image_map", "bump_map", "image_pattern", "julia", "mandel", "magnet", "leopard", "marble",
        "object", "onion", "pavement", "pigment_pattern", "planar", "quilted", "radial", "ripples", "slope",
        "spherical", "spiral1", "spiral2", "spotted", "square", "tiling", "triangular", "waves", "wood",
        "wrinkles", "uv_mapping", "tiles", "material_map"};
    static_assert(std::size(names) == std::size_t(PatternKind::MaterialMap) + 1);
    return names[std::size_t(kind)];
}

std::string unevaluatedPart(const Pattern& pattern) {
    if (!evaluable(pattern.kind)) return patternName(pattern.kind);
    if (pattern.warps.turbulence && pattern.warps.turbulence->amount != glm::dvec3(0.0)) return "turbulence";
    for (const Warp& warp : pattern.warps.warps)
        if (!std::holds_alternative<TransformWarp>(warp)) return "warp";
    if (pattern.wave == WaveType::Sine || pattern.wave == WaveType::Scallop) return "sine and scallop waves";
    return {};
}

glm::dvec3 patternPoint(const Pattern& pattern, const glm::dvec3& point) {
    glm::dvec3 p = point;
    for (auto warp = pattern.warps.warps.rbegin(); warp != pattern.warps.warps.rend(); ++warp)
        if (const auto* transform = std::get_if<TransformWarp>(&*warp)) p = transform->transform.inversePoint(p);
    return p;
}

double patternValue(const Pattern& pattern, const glm::dvec3& point) {
    double value = 0.0;
    switch (pattern.kind) {
    case PatternKind::Checker: value = checker(point); break;
    case PatternKind::Gradient: value = gradient(point, pattern.gradient); break;
    case PatternKind::Brick: value = brick(point, pattern.brick); break;
    case PatternKind::Hexagon: value = hexagon(point); break;
    default: break;
    }
    // POV-Ray wraps just beyond 1, so that a ramp reaches its map's last entry.
    if (pattern.frequency != 0.0) value = std::fmod(value * pattern.frequency + pattern.phase, 1.00001);
    if (value < 0.0) value -= std::floor(value);  // negative frequencies
    switch (pattern.wave) {
    case WaveType::Ramp: break;
    case WaveType::Sine: value = (1.0 + std::sin(value * 2.0 * M_PI)) * 0.5; break;
    case WaveType::Triangle: value = triangleWave(value); break;
    case WaveType::Scallop: value = std::fabs(std::sin(value * 0.5 * 2.0 * M_PI)); break;
    case WaveType::Cubic: value = value * value * (-2.0 * value + 3.0); break;
    case WaveType::Poly: value = std::pow(value, pattern.waveExponent); break;
    }
    return value;
}

}  // namespace povtrace
