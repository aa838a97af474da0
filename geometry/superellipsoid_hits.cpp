#include "geometry/superellipsoid_hits.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's tolerances for this shape. Distances along the ray are in units of its object-space
// direction made unit length, except the accepted depth, which is in the ray's own units.
constexpr double kDepthTolerance = 1e-4;  // a nearer hit is the surface the ray starts on
constexpr double kMaxDistance = 1e7;
constexpr double kZeroTolerance = 1e-10;  // |f| below it is a root
constexpr double kEpsilon = 1e-10;
constexpr double kBoxHalfWidth = 1.01;    // the box the ray is clipped to, a little wider than the shape
constexpr int kMaxIterations = 20;

// The planes through the origin where |x|, |y|, |z| change order or sign: between two of them along
// a ray the function is smooth and, in practice, has at most one root.
constexpr glm::dvec3 kPieceBorders[] = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1},
                                        {0, 1, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

struct Exponents {
    double xy;  // 2/e
    double z;   // 2/n
};

Exponents exponentsOf(const Superellipsoid& s) { return {2.0 / s.eastWest, 2.0 / s.northSouth}; }

// x^e with the products POV-Ray uses for small whole powers (pow rounds them differently).
double power(double x, double e) {
    const int whole = int(e);
    if (e != double(whole)) return std::pow(x, e);
    const double x2 = x * x;
    switch (whole) {
    case 0: return 1.0;
    case 1: return x;
    case 2: return x2;
    case 3: return x2 * x;
    case 4: return x2 * x2;
    case 5: return x2 * x2 * x;
    case 6: return x2 * x2 * x2;
    default: return std::pow(x, e);
    }
}

// (a^e + b^e)^(1/e) for a, b >= 0, written around the larger so that neither power overflows.
double combined(double a, double b, double e) {
    const double big = std::max(a, b), small = std::min(a, b);
    if (a > b || b != 0) {
        double g = 1 + power(small / big, e);
        if (g != 1) g = power(g, 1 / e);
        return g * big;
    }
    return 0.0;
}

// The ray's span inside the box -1.01..1.01, or false when it misses or the box is behind it.
bool clipToBox(const glm::dvec3& p, const glm::dvec3& d, double& near, double& far) {
    near = -INFINITY, far = INFINITY;
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(d[axis]) <= kEpsilon) {
            if (p[axis] < -kBoxHalfWidth || p[axis] > kBoxHalfWidth) return false;
            continue;
        }
        double t1 = (-kBoxHalfWidth - p[axis]) / d[axis], t2 = (kBoxHalfWidth - p[axis]) / d[axis];
        if (t1 > t2) std::swap(t1, t2);
        near = std::max(near, t1);
        far = std::min(far, t2);
        if (far < kEpsilon || near > far) return false;
    }
    return true;
}

// Closes in on the root between two points of opposite sign, by secant and bisection steps, keeping
// whichever of the two lands nearer zero.
glm::dvec3 refineRoot(const Superellipsoid& s, double v0, glm::dvec3 p0, double v1, glm::dvec3 p1) {
    for (int i = 0; i < kMaxIterations; ++i) {
        if (std::abs(v0) < kZeroTolerance) return p0;
        if (std::abs(v1) < kZeroTolerance) return p1;
        const glm::dvec3 secant = p0 + std::abs(v0) / std::abs(v1 - v0) * (p1 - p0);
        const glm::dvec3 middle = p0 + 0.5 * (p1 - p0);
        const double vs = superellipsoidValue(s, secant), vm = superellipsoidValue(s, middle);
        if (vs * vm < 0) {
            v0 = vs, p0 = secant, v1 = vm, p1 = middle;
            continue;
        }
        const bool secantBetter = std::abs(vs) < std::abs(vm);
        const double v = secantBetter ? vs : vm;
        const glm::dvec3 q = secantBetter ? secant : middle;
        if (v0 * v < 0) v1 = v, p1 = q;
        else v0 = v, p0 = q;
    }
    return std::abs(v0) < std::abs(v1) ? p0 : p1;
}

// With no change of sign over [t0, t1] the ray may still dip through the surface: Newton's steps
// from t0 look for a crossing, giving up as soon as the function turns away from zero.
bool findHiddenRoot(const Superellipsoid& s, const glm::dvec3& origin, const glm::dvec3& d, double t0,
                    const glm::dvec3& p0, double v0, double t1, double& t) {
    double dt0 = t0, dt1 = t0 + 0.0001 * (t1 - t0);
    const double maxStep = t1 - t0;
    for (int i = 0; dt0 < t1 && i < kMaxIterations; ++i) {
        const glm::dvec3 p1 = origin + dt1 * d;
        const double v1 = superellipsoidValue(s, p1);
        if (v0 * v1 < 0) {
            t = glm::length(refineRoot(s, v0, p0, v1, p1) - origin);
            return true;
        }
        if (std::abs(v1) < kZeroTolerance) {
            t = dt1;
            return true;
        }
        if ((v0 > 0 && v1 > v0) || (v0 < 0 && v1 < v0) || v1 == v0) return false;
        const double step = v1 * (dt1 - dt0) / (v1 - v0);
        if (std::abs(step) > maxStep) return false;
        v0 = v1;
        dt0 = dt1;
        dt1 -= step;
    }
    return false;
}

}  // namespace

double superellipsoidValue(const Superellipsoid& s, const glm::dvec3& p) {
    const Exponents e = exponentsOf(s);
    return combined(combined(std::abs(p.x), std::abs(p.y), e.xy), std::abs(p.z), e.z) - 1;
}

glm::dvec3 superellipsoidNormal(const Superellipsoid& s, const glm::dvec3& p) {
    // The gradient, scaled by a positive factor that keeps every term finite; on the surface
    // (|x|^a + |y|^a)^(b/a) = 1 - |z|^b stands in for the first term.
    const Exponents e = exponentsOf(s);
    double zPower = 0, nz = 0;
    if (p.z != 0) {
        zPower = power(std::abs(p.z), e.z);
        nz = zPower / p.z;
    }
    double ratio = 0, nx = p.x, ny = p.y;
    if (std::abs(p.x) > std::abs(p.y)) {
        ratio = power(std::abs(p.y / p.x), e.xy);
        nx = (1 - zPower) / p.x;
        ny = p.y != 0 ? (1 - zPower) * ratio / p.y : 0;
    } else if (p.y != 0) {
        ratio = power(std::abs(p.x / p.y), e.xy);
        nx = p.x != 0 ? (1 - zPower) * ratio / p.x : 0;
        ny = (1 - zPower) / p.y;
    }
    return {nx, ny, nz * (1 + ratio)};
}

void superellipsoidHits(const Superellipsoid& s, const Ray& ray, double minDistance, double maxDistance,
                        std::vector<LocalHit>& hits) {
    const double length = glm::length(ray.direction);
    if (length == 0) return;
    const glm::dvec3 origin = ray.origin, d = ray.direction / length;
    double near, far;
    if (!clipToBox(origin, d, near, far) || far < kDepthTolerance) return;
    near = std::max(near, kDepthTolerance);

    // Samples: the box's ends and every crossing of a piece border between them (widened a hair,
    // since the ends lie on borders of the box and rounding could lose them).
    std::array<double, 2 + std::size(kPieceBorders)> samples;
    int count = 0;
    samples[count++] = near;
    samples[count++] = far;
    const double slack = kEpsilon * (far - near);
    for (const glm::dvec3& border : kPieceBorders) {
        const double slope = glm::dot(d, border);
        if (std::abs(slope) < kEpsilon) continue;
        const double t = -glm::dot(origin, border) / slope;
        if (t >= near - slack && t <= far + slack) samples[count++] = t;
    }
    std::sort(samples.begin(), samples.begin() + count);

    // A root at distance t (unit-direction units); false where POV-Ray would not take it.
    auto accept = [&](double t) {
        const double depth = t / length;
        if (depth <= kDepthTolerance || depth >= kMaxDistance) return false;
        const glm::dvec3 p = ray.at(depth);
        if (depth > minDistance && depth < maxDistance) hits.push_back({depth, superellipsoidNormal(s, p)});
        return true;
    };

    glm::dvec3 p0 = origin + samples[0] * d;
    double v0 = superellipsoidValue(s, p0);
    if (std::abs(v0) < kZeroTolerance) accept(samples[0]);
    for (int i = 1; i < count; ++i) {
        const glm::dvec3 p1 = origin + samples[i] * d;
        const double v1 = superellipsoidValue(s, p1);
        if (std::abs(v1) < kZeroTolerance) {
            accept(samples[i]);
        } else if (v0 * v1 < 0) {
            accept(glm::length(refineRoot(s, v0, p0, v1, p1) - origin));
        } else {
            double t;
            // POV-Ray stops looking along this ray once such a root is turned down.
            if (findHiddenRoot(s, origin, d, samples[i - 1], p0, v0, samples[i], t) && !accept(t)) break;
        }
        v0 = v1;
        p0 = p1;
    }
}

bool superellipsoidInside(const Superellipsoid& s, const glm::dvec3& p) { return superellipsoidValue(s, p) < kEpsilon; }

}  // namespace povtrace
