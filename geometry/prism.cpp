#include "geometry/prism.h"

#include "geometry/polynomial_solver.h"
#include "geometry/spline_segment.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON, its prism's DEPTH_TOLERANCE (the nearest hit kept) and MAX_DISTANCE.
constexpr double kEpsilon = 1e-10;
constexpr double kDepthTolerance = 1e-4;
constexpr double kMaxDistance = 1e7;

// POV-Ray's normals: across the outline's slope, outward when the outline runs counter-clockwise
// seen from +y; leaning in with the cone for a conic sweep (straight up at its apex and on the
// caps, whichever cap).
glm::dvec3 sideNormal(const Prism& prism, const SplineSegment& s, double w, const glm::dvec3& p) {
    const glm::dvec2 slope = s.slope(w);
    if (!prism.conicSweep) return {slope.y, 0.0, -slope.x};
    if (std::abs(p.y) <= kEpsilon) return {0, 1, 0};
    return {slope.y, -(p.x * slope.y - p.z * slope.x) / p.y, -slope.x};
}

// The roots w of the piece's equation, highest power first in c (a cubic's four terms whatever
// the spline; the lower splines' leading ones are zero and not looked at).
int pieceRoots(const Prism& prism, const double c[4], PolynomialRoots& w) {
    switch (prism.spline) {
    case OutlineSpline::Linear:
        if (std::abs(c[2]) <= kEpsilon) return 0;
        w[0] = -c[3] / c[2];
        return 1;
    case OutlineSpline::Quadratic: return solvePolynomial(2, c + 1, false, 0.0, w);
    default: return solvePolynomial(3, c, prism.sturm, 0.0, w);
    }
}

}  // namespace

bool insideOutline(const Prism& prism, double u, double v) {
    int crossings = 0;
    PrismOutline outline(prism);
    SplineSegment s;
    while (outline.next(s)) {
        // Only pieces that reach the point's v somewhere at or beyond its u can cross the ray.
        if (v < s.low.y || v > s.high.y || u > s.high.x) continue;
        const double c[4] = {s.a.y, s.b.y, s.c.y, s.d.y - v};
        PolynomialRoots w;
        for (int n = solvePolynomial(3, c, prism.sturm, 0.0, w); n-- > 0;) {
            if (w[n] >= 0.0 && w[n] <= 1.0 && s.at(w[n]).x - u >= 0.0) ++crossings;
        }
    }
    return crossings % 2 == 1;
}

void prismHits(const Prism& prism, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    if (prism.unclosed) return;
    const double length = glm::length(ray.direction);
    if (length == 0) return;
    const glm::dvec3 p = ray.origin, d = ray.direction / length;
    const double low = prism.height1, high = prism.height2;
    auto acceptable = [&](double t) { return t > kDepthTolerance && t < kMaxDistance && t > lo && t < hi; };

    if (std::abs(d.y) < kEpsilon) {
        if (p.y < low || p.y > high) return;
    } else if (!prism.open) {
        // The top cap first, then the bottom one; a conic sweep has none at height zero.
        for (const double h : {high, low}) {
            if (prism.conicSweep && std::abs(h) <= kEpsilon) continue;
            const double k = (h - p.y) / d.y;
            if (k <= kDepthTolerance || k >= kMaxDistance) continue;
            const double scale = prism.conicSweep ? h : 1.0;
            if (insideOutline(prism, (p.x + k * d.x) / scale, (p.z + k * d.z) / scale) && acceptable(k / length))
                hits.push_back({k / length, {0, 1, 0}});
        }
    }
    if (std::abs(d.x) <= kEpsilon && std::abs(d.z) <= kEpsilon) return;

    // Linear sweep: the piece's point lies on the ray's shadow in the x-z plane. Conic sweep: on the
    // plane through the origin and the ray, where the point <x(w) y, y, z(w) y> lies for any y.
    const double k1 = p.z * d.y - p.y * d.z, k2 = p.y * d.x - p.x * d.y, k3 = p.x * d.z - p.z * d.x;
    PrismOutline outline(prism);
    SplineSegment s;
    std::size_t index = 0;
    for (; outline.next(s); ++index) {
        double c[4];
        const glm::dvec2* terms[4] = {&s.a, &s.b, &s.c, &s.d};
        for (int i = 0; i < 4; ++i) {
            const glm::dvec2& t = *terms[i];
            if (prism.conicSweep) c[i] = t.x * k1 + t.y * k2 + (i == 3 ? k3 : 0.0);
            else if (i < 3) c[i] = t.x * d.z - t.y * d.x;
            else c[i] = d.z * (t.x - p.x) - d.x * (t.y - p.z);
        }
        PolynomialRoots w;
        for (int n = pieceRoots(prism, c, w); n-- > 0;) {
            if (w[n] < 0.0 || w[n] > 1.0) continue;
            const glm::dvec2 q = s.at(w[n]);
            double k;
            if (!prism.conicSweep) {
                k = std::abs(d.x) > kEpsilon ? (q.x - p.x) / d.x : (q.y - p.z) / d.z;
            } else if (const double across = d.x - q.x * d.y; std::abs(across) > kEpsilon) {
                k = (q.x * p.y - p.x) / across;
            } else if (const double along = d.z - q.y * d.y; std::abs(along) > kEpsilon) {
                k = (q.y * p.y - p.z) / along;
            } else {
                continue;
            }
            const double h = p.y + k * d.y;
            if (h < low || h > high || !acceptable(k / length)) continue;
            hits.push_back({k / length, sideNormal(prism, s, w[n], ray.at(k / length))});
        }
    }
}

bool prismInside(const Prism& prism, const glm::dvec3& point) {
    if (point.y < prism.height1 || point.y >= prism.height2) return false;
    double u = point.x, v = point.z;
    if (prism.conicSweep) {
        if (std::abs(point.y) > kEpsilon) u /= point.y, v /= point.y;
        else u = v = HUGE_VAL;
    }
    return insideOutline(prism, u, v);
}

PrismExtent prismExtent(const Prism& prism) {
    glm::dvec2 low(INFINITY), high(-INFINITY);
    PrismOutline outline(prism);
    SplineSegment s;
    while (outline.next(s)) low = glm::min(low, s.low), high = glm::max(high, s.high);
    if (low.x > high.x) low = high = glm::dvec2(0.0);
    if (prism.conicSweep) {
        // The outline's rectangle at both heights.
        const double h1 = prism.height1, h2 = prism.height2;
        const glm::dvec2 a = low * h1, b = low * h2, c = high * h1, e = high * h2;
        low = glm::min(glm::min(a, b), glm::min(c, e));
        high = glm::max(glm::max(a, b), glm::max(c, e));
    }
    return {{low.x, prism.height1, low.y}, {high.x, prism.height2, high.y}};
}

}  // namespace povtrace
