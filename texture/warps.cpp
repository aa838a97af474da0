#include "texture/warps.h"

#include "scene/noise.h"
#include "texture/pattern_random.h"
#include "texture/waveforms.h"

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;             // POV-Ray's EPSILON
constexpr double kCoordinateLimit = 1.0e17;    // POV-Ray's COORDINATE_LIMIT
constexpr double kSmallTolerance = 0.001;      // POV-Ray's Small_Tolerance

// Moves the point by the vector noise, each axis by its own amount.
glm::dvec3 turbulent(const glm::dvec3& p, const Turbulence& t) {
    const glm::dvec3 d = dturbulence(p, {t.octaves, t.lambda, t.omega});
    return {p.x + d.x * t.amount.x, p.y + d.y * t.amount.y, p.z + d.z * t.amount.z};
}

// Every |width| along the axis the pattern starts again, shifted by the offset once per block; odd
// blocks are mirrored where the flip says. POV-Ray keeps the width and the block number in single
// precision, and multiplies them so.
glm::dvec3 repeated(const glm::dvec3& p, const RepeatWarp& warp) {
    glm::dvec3 r = p;
    const int axis = warp.axis;
    const float width = float(warp.width);
    const float block = float(std::floor(p[axis] / double(width)));
    r[axis] = p[axis] - double(block * width);
    if (int(block) & 1) {
        r *= warp.flip;
        if (warp.flip[axis] < 0) r[axis] = double(width) + r[axis];
    }
    return r + double(block) * warp.offset;
}

// Points within the radius are pulled toward the centre (pushed away when inverted), the more the
// nearer; with `repeat` every block has its own hole, moved at random by `turbulence`.
glm::dvec3 blackHole(const glm::dvec3& p, const BlackHoleWarp& warp) {
    glm::dvec3 centre = warp.center;
    if (warp.repeat) {
        // POV-Ray's parser keeps each repeated hole inside its block: along every axis that repeats,
        // the centre at least a radius in, the block at least as long as centre, radius and the
        // random shift together (and none at all below 0.001).
        glm::dvec3 every = *warp.repeat;
        const glm::dvec3 shift = warp.uncertainty.value_or(glm::dvec3(0.0));
        for (int i = 0; i < 3; ++i) {
            if (every[i] <= 0.0) continue;
            centre[i] = std::max(centre[i], warp.radius);
            every[i] = std::max(every[i], centre[i] + warp.radius + shift[i]);
            if (every[i] < kSmallTolerance) every[i] = 0.0;
        }
        int block[3] = {0, 0, 0};
        for (int i = 0; i < 3; ++i)
            if (every[i] >= kEpsilon) block[i] = int(std::floor(p[i] / every[i]));
        if (warp.uncertainty) {
            const int seed = hashCell(block[0], block[1], block[2]);
            for (int i = 0; i < 3; ++i) centre[i] += patternRandom(std::size_t(seed + i)) * (*warp.uncertainty)[i];
        }
        for (int i = 0; i < 3; ++i) centre[i] += every[i] * block[i];
    }
    glm::dvec3 delta = p - centre;
    const double distance = std::sqrt(delta.x * delta.x + delta.y * delta.y + delta.z * delta.z);
    if (distance >= warp.radius || warp.type != 0) return p;
    // 0 on the rim, 1 at the centre, raised to the falloff; never more than all the way.
    const double nearness = (warp.radius - distance) / warp.radius;
    const double strength = std::min(std::pow(nearness, warp.falloff) * warp.strength, 1.0);
    delta *= warp.inverse ? -strength : strength;
    return p + delta;
}

// The mapped coordinates (x, y, z) laid along the warp's orientation: as they are for +z, otherwise
// turned as POV-Ray turns them.
glm::dvec3 oriented(const glm::dvec3& o, double x, double y, double z) {
    if (o.x == 0.0 && o.y == 0.0 && o.z == 1.0) return {x, y, z};
    return {o.x * z + o.y * x + o.z * x, o.x * y + o.y * -z + o.z * y, o.x * -x + o.y * y + o.z * z};
}

// The angle about y from +x, 0 to 2 pi, of a point at `length` from the axis.
double angleAboutY(double x, double z, double length) {
    if (z == 0.0) return x > 0 ? 0.0 : M_PI;
    const double theta = std::acos(x / length);
    return z < 0.0 ? kTwoPi - theta : theta;
}

glm::dvec3 cylindrical(const glm::dvec3& p, const MappingWarp& warp) {
    const double length = std::sqrt(p.x * p.x + p.z * p.z);
    if (length == 0.0) return p;
    double theta = angleAboutY(p.x, p.z, length) / kTwoPi;
    if (warp.distanceExponent == 1.0) theta *= length;
    else if (warp.distanceExponent != 0.0) theta *= std::pow(length, warp.distanceExponent);
    return oriented(warp.orientation, theta, p.y, length);
}

glm::dvec3 spherical(const glm::dvec3& p, const MappingWarp& warp) {
    const double distance = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (distance == 0.0) return p;
    const double x = p.x / distance, y = p.y / distance, z = p.z / distance;
    double phi = 0.5 + std::asin(y) / M_PI;
    const double length = std::sqrt(x * x + z * z);
    double theta = length == 0.0 ? 0.0 : angleAboutY(x, z, length) / kTwoPi;
    if (warp.distanceExponent == 1.0) {
        theta *= distance;
        phi *= distance;
    } else if (warp.distanceExponent != 0.0) {
        theta *= std::pow(distance, warp.distanceExponent);
        phi *= std::pow(distance, warp.distanceExponent);
    }
    return oriented(warp.orientation, theta, phi, distance);
}

glm::dvec3 toroidal(const glm::dvec3& p, const MappingWarp& warp) {
    double length = std::sqrt(p.x * p.x + p.z * p.z);
    if (length == 0.0) return p;
    double theta = 0.0 - angleAboutY(p.x, p.z, length);
    // The point turned about y into the x-y plane, measured from the ring.
    const double x = length - warp.majorRadius;
    length = std::sqrt(x * x + p.y * p.y);
    double phi = std::acos(-x / length);
    if (p.y > 0.0) phi = kTwoPi - phi;
    theta /= -kTwoPi;
    phi /= kTwoPi;
    if (warp.distanceExponent == 1.0) {
        theta *= length;
        phi *= length;
    } else if (warp.distanceExponent != 0.0) {
        theta *= std::pow(length, warp.distanceExponent);
        phi *= std::pow(length, warp.distanceExponent);
    }
    return oriented(warp.orientation, theta, phi, length);
}

glm::dvec3 planar(const glm::dvec3& p, const PlanarWarp& warp) { return oriented(warp.orientation, p.x, p.y, warp.offset); }

// A point on an origin-centred cube to the x-y plane, as a uv-mapped box lays its faces out.
glm::dvec3 cubic(const glm::dvec3& p) {
    const double x = p.x, y = p.y, z = p.z;
    const double ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
    constexpr double third = 1.0 / 3.0;
    if (x >= 0 && x >= ay && x >= az) return {0.75 - 0.25 * (z / x + 1.0) / 2.0, third + third * (y / x + 1.0) / 2.0, x};
    if (y >= 0 && y >= ax && y >= az) return {0.25 + 0.25 * (x / y + 1.0) / 2.0, 1.0 - third * (z / y + 1.0) / 2.0, y};
    if (z >= 0 && z >= ax && z >= ay) return {0.25 + 0.25 * (x / z + 1.0) / 2.0, third + third * (y / z + 1.0) / 2.0, z};
    if (x < 0 && x <= -ay && x <= -az) return {0.25 * (z / -x + 1.0) / 2.0, third + third * (y / -x + 1.0) / 2.0, -x};
    if (y < 0 && y <= -ax && y <= -az) return {0.25 + 0.25 * (x / -y + 1.0) / 2.0, third * (z / -y + 1.0) / 2.0, -y};
    return {1.0 - 0.25 * (x / -z + 1.0) / 2.0, third + third * (y / -z + 1.0) / 2.0, -z};
}

struct WarpVisitor {
    glm::dvec3 p;
    void operator()(const TransformWarp& w) { p = w.transform.inversePoint(p); }
    void operator()(const TurbulenceWarp& w) { p = turbulent(p, w.turbulence); }
    void operator()(const RepeatWarp& w) { p = repeated(p, w); }
    void operator()(const BlackHoleWarp& w) { p = blackHole(p, w); }
    void operator()(const MappingWarp& w) {
        switch (w.kind) {
        case MappingWarp::Kind::Cylindrical: p = cylindrical(p, w); break;
        case MappingWarp::Kind::Spherical: p = spherical(p, w); break;
        case MappingWarp::Kind::Toroidal: p = toroidal(p, w); break;
        }
    }
    void operator()(const PlanarWarp& w) { p = planar(p, w); }
    void operator()(const CubicWarp&) { p = cubic(p); }
};

// Marble and wood read the classic turbulence themselves instead of being moved by it.
bool movedByClassicTurbulence(PatternKind kind) {
    return kind != PatternKind::Marble && kind != PatternKind::Wood && kind != PatternKind::None;
}

}  // namespace

glm::dvec3 patternPoint(const Pattern& pattern, const glm::dvec3& point) {
    WarpVisitor visitor{point};
    const WarpChain& chain = *pattern.warps;
    for (auto warp = chain.warps.rbegin(); warp != chain.warps.rend(); ++warp) std::visit(visitor, *warp);
    if (chain.turbulence && movedByClassicTurbulence(pattern.kind)) visitor.p = turbulent(visitor.p, *chain.turbulence);
    glm::dvec3 p = visitor.p;
    for (int i = 0; i < 3; ++i) p[i] = std::clamp(p[i], -kCoordinateLimit, kCoordinateLimit);
    return p;
}

}  // namespace povtrace
