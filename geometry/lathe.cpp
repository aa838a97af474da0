#include "geometry/lathe.h"

#include "geometry/polynomial_solver.h"
#include "geometry/spline_segment.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON, its lathe's DEPTH_TOLERANCE (the nearest hit kept) and MAX_DISTANCE.
constexpr double kEpsilon = 1e-10;
constexpr double kDepthTolerance = 1e-4;
constexpr double kMaxDistance = 1e7;

// The normal POV-Ray gives: the outline's slope turned a quarter about the axis, not normalised,
// and pointing whichever way the points run; straight up on the axis.
glm::dvec3 latheNormal(const SplineSegment& s, double w, const glm::dvec3& p) {
    const double r2 = p.x * p.x + p.z * p.z;
    if (r2 <= kEpsilon) return {0, 1, 0};
    const glm::dvec2 slope = s.slope(w);
    return {slope.y * p.x, -slope.x * std::sqrt(r2), slope.y * p.z};
}

// The equation for a piece's parameter w along a ray of unit direction d from p: with the ray's
// height matching the outline's, k = (y(w) - p.y) / d.y, the squared distance from the axis
// |p.xz|^2 + 2 m k + r k^2 equals x(w)^2; times d.y^2 it is a polynomial in w. Highest power first.
int pieceEquation(OutlineSpline kind, const SplineSegment& s, const glm::dvec3& p, const glm::dvec3& d, double* c) {
    const double r = d.x * d.x + d.z * d.z, m = d.x * p.x + d.z * p.z, dy2 = d.y * d.y;
    const double rise = s.d.y - p.y;  // the piece's starting height above the ray's origin
    const double last = rise * (rise * r + 2.0 * d.y * m) + dy2 * (p.x * p.x + p.z * p.z - s.d.x * s.d.x);
    const double nextToLast = 2.0 * (s.c.y * (rise * r + d.y * m) - s.c.x * s.d.x * dy2);
    switch (kind) {
    case OutlineSpline::Linear:
        c[0] = s.c.y * s.c.y * r - s.c.x * s.c.x * dy2;
        c[1] = nextToLast;
        c[2] = last;
        return 2;
    case OutlineSpline::Quadratic:
        c[0] = s.b.y * s.b.y * r - s.b.x * s.b.x * dy2;
        c[1] = 2.0 * (s.b.y * s.c.y * r - s.b.x * s.c.x * dy2);
        c[2] = r * (2.0 * s.b.y * rise + s.c.y * s.c.y) + 2.0 * s.b.y * d.y * m - (2.0 * s.b.x * s.d.x + s.c.x * s.c.x) * dy2;
        c[3] = nextToLast;
        c[4] = last;
        return 4;
    default:
        c[0] = s.a.y * s.a.y * r - s.a.x * s.a.x * dy2;
        c[1] = 2.0 * (s.a.y * s.b.y * r - s.a.x * s.b.x * dy2);
        c[2] = (2.0 * s.a.y * s.c.y + s.b.y * s.b.y) * r - (2.0 * s.a.x * s.c.x + s.b.x * s.b.x) * dy2;
        c[3] = 2.0 * ((s.a.y * s.d.y + s.b.y * s.c.y - s.a.y * p.y) * r + s.a.y * d.y * m -
                      (s.a.x * s.d.x + s.b.x * s.c.x) * dy2);
        c[4] = (2.0 * s.b.y * rise + s.c.y * s.c.y) * r + 2.0 * s.b.y * d.y * m - (2.0 * s.b.x * s.d.x + s.c.x * s.c.x) * dy2;
        c[5] = nextToLast;
        c[6] = last;
        return 6;
    }
}

}  // namespace

void latheHits(const Lathe& lathe, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    const double length = glm::length(ray.direction);
    if (length == 0) return;
    const glm::dvec3 p = ray.origin, d = ray.direction / length;
    // Linear pieces make quadratics, solved in closed form whatever sturm says; the others quartics
    // and sextics (sextics always go to the Sturm solver, unless vanishing leading terms lower them).
    const bool sturm = lathe.sturm && lathe.spline != OutlineSpline::Linear;
    auto keep = [&](double t, const SplineSegment& s, double w) {
        if (t > kDepthTolerance && t < kMaxDistance && t > lo && t < hi)
            hits.push_back({t, latheNormal(s, w, ray.at(t))});
    };
    const std::size_t count = latheSegmentCount(lathe);
    for (std::size_t i = 0; i < count; ++i) {
        const SplineSegment s = latheSegment(lathe, i);
        if (!crossesShell(revolutionShell(s.low.x, s.high.x, s.low.y, s.high.y), p, d)) continue;
        double c[7];
        PolynomialRoots roots;
        const int degree = pieceEquation(lathe.spline, s, p, d, c);
        for (int n = solvePolynomial(degree, c, sturm, 0.0, roots); n-- > 0;) {
            const double w = roots[n];
            if (w < 0.0 || w > 1.0) continue;
            if (std::abs(d.y) > kEpsilon) {
                keep((s.at(w).y - p.y) / (d.y * length), s, w);
                continue;
            }
            // A level ray: where it is as far from the axis as the outline at w.
            const double radius = s.at(w).x;
            const double level[3] = {d.x * d.x + d.z * d.z, 2.0 * (d.x * p.x + d.z * p.z),
                                     p.x * p.x + p.z * p.z - radius * radius};
            PolynomialRoots k;
            for (int j = solvePolynomial(2, level, false, 0.0, k); j-- > 0;) keep(k[j] / length, s, w);
        }
    }
}

bool latheInside(const Lathe& lathe, const glm::dvec3& point) {
    const RevolutionExtent extent = latheExtent(lathe);
    if (point.y < extent.low || point.y > extent.high) return false;
    const double r = std::sqrt(point.x * point.x + point.z * point.z);
    const std::size_t count = latheSegmentCount(lathe);
    double innerRadius = INFINITY;
    for (std::size_t i = 0; i < count; ++i) innerRadius = std::min(innerRadius, latheSegment(lathe, i).low.x);
    if (r < innerRadius || r > extent.radius) return false;
    int crossings = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const SplineSegment s = latheSegment(lathe, i);
        if (point.y < s.low.y - kEpsilon || point.y > s.high.y + kEpsilon) continue;
        // Where the piece reaches the point's height, and whether it is out beyond the point there.
        const double height[4] = {s.a.y, s.b.y, s.c.y, s.d.y - point.y};
        PolynomialRoots w;
        for (int n = solvePolynomial(3, height, lathe.sturm, 0.0, w); n-- > 0;) {
            if (w[n] >= 0.0 && w[n] <= 1.0 && s.at(w[n]).x - r >= 0.0) ++crossings;
        }
    }
    return crossings % 2 == 1;
}

RevolutionExtent latheExtent(const Lathe& lathe) {
    RevolutionExtent extent{-INFINITY, INFINITY, -INFINITY};
    const std::size_t count = latheSegmentCount(lathe);
    for (std::size_t i = 0; i < count; ++i) {
        const SplineSegment s = latheSegment(lathe, i);
        extent.radius = std::max(extent.radius, s.high.x);
        extent.low = std::min(extent.low, s.low.y);
        extent.high = std::max(extent.high, s.high.y);
    }
    return extent;
}

}  // namespace povtrace
