#include "geometry/sor.h"

#include "geometry/polynomial_solver.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON, its sor's DEPTH_TOLERANCE (also the smallest squared cap radius drawn) and
// MAX_DISTANCE.
constexpr double kEpsilon = 1e-10;
constexpr double kDepthTolerance = 1e-4;
constexpr double kMaxDistance = 1e7;

// One piece: r^2(y) = ((a y + b) y + c) y + d for heights low to high, within radii r1 to r2.
struct SorPiece {
    double a, b, c, d;
    double r1, r2, low, high;
    double radiusSquared(double y) const { return y * (y * (y * a + b) + c) + d; }
    double slope(double y) const { return y * (3.0 * a * y + 2.0 * b) + c; }  // of r^2
};

std::size_t pieceCount(const Sor& sor) { return sor.points.size() >= 4 ? sor.points.size() - 3 : 0; }

// Solves the 4x4 system m x = k by Gaussian elimination with partial pivoting.
void solve4(double m[4][4], double k[4], double x[4]) {
    for (int col = 0; col < 4; ++col) {
        int pivot = col;
        for (int row = col + 1; row < 4; ++row)
            if (std::abs(m[row][col]) > std::abs(m[pivot][col])) pivot = row;
        std::swap(m[col], m[pivot]);
        std::swap(k[col], k[pivot]);
        for (int row = col + 1; row < 4; ++row) {
            const double f = m[row][col] / m[col][col];
            for (int j = col; j < 4; ++j) m[row][j] -= f * m[col][j];
            k[row] -= f * k[col];
        }
    }
    for (int row = 3; row >= 0; --row) {
        double sum = k[row];
        for (int j = row + 1; j < 4; ++j) sum -= m[row][j] * x[j];
        x[row] = sum / m[row][row];
    }
}

// Piece i runs from point i + 1 to point i + 2: it meets their squared radii, and has there the
// slopes of the chords from the point before to the point after each.
SorPiece piece(const Sor& sor, std::size_t i) {
    const glm::dvec2* p = &sor.points[i];
    double k[4] = {p[1].x * p[1].x, p[2].x * p[2].x,
                   2.0 * p[1].x * ((p[2].x - p[0].x) / (p[2].y - p[0].y)),
                   2.0 * p[2].x * ((p[3].x - p[1].x) / (p[3].y - p[1].y))};
    const double y1 = p[1].y, y2 = p[2].y;
    double m[4][4] = {{y1 * y1 * y1, y1 * y1, y1, 1.0},
                      {y2 * y2 * y2, y2 * y2, y2, 1.0},
                      {3.0 * y1 * y1, 2.0 * y1, 1.0, 0.0},
                      {3.0 * y2 * y2, 2.0 * y2, 1.0, 0.0}};
    double coefficients[4];
    solve4(m, k, coefficients);
    for (double& c : coefficients)
        if (std::abs(c) < kEpsilon) c = 0.0;
    SorPiece s{coefficients[0], coefficients[1], coefficients[2], coefficients[3], 0, 0, y1, y2};
    // The radius at the ends and, as POV-Ray finds them, at the extremes of r^2 between them (the
    // extreme from root n replacing candidate n).
    double x[4] = {p[1].x, p[2].x, p[1].x, p[2].x};
    const double slope[3] = {3.0 * s.a, 2.0 * s.b, s.c};
    PolynomialRoots roots;
    for (int n = solvePolynomial(2, slope, false, 0.0, roots); n-- > 0;)
        if (roots[n] >= y1 && roots[n] <= y2) x[n] = std::sqrt(s.radiusSquared(roots[n]));
    s.r1 = std::min(std::min(x[0], x[1]), std::min(x[2], x[3]));
    s.r2 = std::max(std::max(x[0], x[1]), std::max(x[2], x[3]));
    return s;
}

glm::dvec3 curveNormal(const SorPiece& s, const glm::dvec3& p) { return {p.x, -0.5 * s.slope(p.y), p.z}; }

}  // namespace

RevolutionExtent sorExtent(const Sor& sor) {
    RevolutionExtent extent{-INFINITY, INFINITY, -INFINITY};
    for (std::size_t i = 0; i < pieceCount(sor); ++i) {
        const SorPiece s = piece(sor, i);
        extent.radius = std::max(extent.radius, s.r2);
        extent.low = std::min(extent.low, s.low);
        extent.high = std::max(extent.high, s.high);
    }
    return extent;
}

void sorHits(const Sor& sor, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    const std::size_t count = pieceCount(sor);
    const double length = glm::length(ray.direction);
    if (count == 0 || length == 0) return;
    const glm::dvec3 p = ray.origin, d = ray.direction / length;
    auto acceptable = [&](double t) { return t > kDepthTolerance && t < kMaxDistance && t > lo && t < hi; };
    if (!sor.open && std::abs(d.y) > kEpsilon) {
        // The caps: discs at the first and last pieces' ends, too small ones left out.
        const SorPiece first = piece(sor, 0), last = piece(sor, count - 1);
        const struct {
            double height, radiusSquared;
            glm::dvec3 normal;
        } caps[] = {{first.low, std::max(0.0, first.radiusSquared(first.low)), {0, -1, 0}},
                    {last.high, std::max(0.0, last.radiusSquared(last.high)), {0, 1, 0}}};
        for (const auto& cap : caps) {
            if (cap.radiusSquared <= kDepthTolerance) continue;
            const double k = (cap.height - p.y) / d.y;
            const double u = p.x + k * d.x, v = p.z + k * d.z;
            if (u * u + v * v <= cap.radiusSquared && acceptable(k / length)) hits.push_back({k / length, cap.normal});
        }
    }
    const double across = d.x * d.x + d.z * d.z;
    for (std::size_t i = 0; i < count; ++i) {
        const SorPiece s = piece(sor, i);
        if (!crossesShell(revolutionShell(s.r1, s.r2, s.low, s.high), p, d)) continue;
        // r^2(p.y + k d.y) = |p.xz + k d.xz|^2, a cubic in k. Highest power first.
        const double c[4] = {s.a * d.y * d.y * d.y, d.y * d.y * (3.0 * s.a * p.y + s.b) - across,
                             d.y * (p.y * (3.0 * s.a * p.y + 2.0 * s.b) + s.c) - 2.0 * (p.x * d.x + p.z * d.z),
                             p.y * (p.y * (s.a * p.y + s.b) + s.c) + s.d - p.x * p.x - p.z * p.z};
        PolynomialRoots roots;
        for (int n = solvePolynomial(3, c, sor.sturm, 0.0, roots); n-- > 0;) {
            const double h = p.y + roots[n] * d.y;
            if (h < s.low || h > s.high) continue;
            const double t = roots[n] / length;
            if (acceptable(t)) hits.push_back({t, curveNormal(s, ray.at(t))});
        }
    }
}

bool sorInside(const Sor& sor, const glm::dvec3& point) {
    const RevolutionExtent extent = sorExtent(sor);
    if (point.y < extent.low || point.y > extent.high) return false;
    const double r2 = point.x * point.x + point.z * point.z;
    if (r2 > extent.radius * extent.radius) return false;
    // The first piece whose heights hold the point decides.
    for (std::size_t i = 0; i < pieceCount(sor); ++i) {
        const SorPiece s = piece(sor, i);
        if (point.y >= s.low && point.y <= s.high) return r2 <= s.radiusSquared(point.y);
    }
    return false;
}

}  // namespace povtrace
