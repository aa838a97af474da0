#include "geometry/bicubic_patch_hits.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's thresholds: below kBezierEpsilon (relative) a cross product counts as degenerate, nearer
// than kBezierTolerance a triangle hit is the surface the ray leaves; two corners closer than
// kCornerEpsilon are one.
constexpr double kBezierEpsilon = 1e-10;
constexpr double kBezierTolerance = 1e-5;
constexpr double kCornerEpsilon = 1e-10;

glm::dvec3 midpoint(const glm::dvec3& a, const glm::dvec3& b) { return 0.5 * (a + b); }

// One de Casteljau halving of the cubic a0..a3 at t = 1/2.
void halveCubic(const std::array<glm::dvec3, 4>& a, std::array<glm::dvec3, 4>& low, std::array<glm::dvec3, 4>& high) {
    const glm::dvec3 a01 = midpoint(a[0], a[1]), a12 = midpoint(a[1], a[2]), a23 = midpoint(a[2], a[3]);
    const glm::dvec3 a012 = midpoint(a01, a12), a123 = midpoint(a12, a23);
    const glm::dvec3 middle = midpoint(a012, a123);
    low = {a[0], a01, a012, middle};
    high = {middle, a123, a23, a[3]};
}

// The ray through the sphere about the net's centroid that holds every control point (and so the
// piece of surface they span).
bool mayHitNet(const BezierNet& net, const Ray& ray) {
    glm::dvec3 center(0.0);
    for (const auto& row : net)
        for (const glm::dvec3& p : row) center += p;
    center /= 16.0;
    double radius2 = 0.0;
    for (const auto& row : net)
        for (const glm::dvec3& p : row) radius2 = std::max(radius2, glm::dot(p - center, p - center));
    const glm::dvec3 toCenter = center - ray.origin;
    const double dd = glm::dot(ray.direction, ray.direction);
    const double along = glm::dot(toCenter, ray.direction);
    return glm::dot(toCenter, toCenter) - along * along / dd <= radius2 + kBezierEpsilon;
}

struct Corner {
    glm::dvec3 point;
    double u, v;
};

// The ray against one flat triangle of a final piece; the normal is the patch's at the corners,
// weighted by the hit's barycentric coordinates.
void triangleHit(const BezierNet& patch, const Corner& c0, const Corner& c1, const Corner& c2, const Ray& ray,
                 double lo, double hi, std::vector<LocalHit>& hits) {
    const glm::dvec3 e1 = c1.point - c0.point, e2 = c2.point - c0.point;
    glm::dvec3 n = glm::cross(e1, e2);
    const double n2 = glm::dot(n, n);
    if (n2 <= kBezierEpsilon * glm::dot(e1, e1) * glm::dot(e2, e2)) return;
    n /= std::sqrt(n2);
    const double slope = glm::dot(ray.direction, n);
    const double length = glm::length(ray.direction);
    if (std::abs(slope) < kBezierEpsilon * length) return;
    const double t = glm::dot(c0.point - ray.origin, n) / slope;
    if (t * length < kBezierTolerance || t <= lo || t >= hi) return;
    // Barycentric coordinates from the dual basis of (e1, e2, n): n is unit and normal to both edges.
    const glm::dvec3 q = ray.at(t) - c0.point;
    const glm::dvec3 dual1 = glm::cross(e2, n), dual2 = glm::cross(n, e1);
    const double a = glm::dot(q, dual1) / glm::dot(e1, dual1), b = glm::dot(q, dual2) / glm::dot(e2, dual2);
    if (a < 0 || b < 0 || a + b > 1) return;
    glm::dvec3 p, n0, n1, n2v;
    bezierSurfacePoint(patch, c0.u, c0.v, p, n0);
    bezierSurfacePoint(patch, c1.u, c1.v, p, n1);
    bezierSurfacePoint(patch, c2.u, c2.v, p, n2v);
    glm::dvec3 normal = (1 - a - b) * n0 + a * n1 + b * n2v;
    if (glm::dot(normal, normal) <= kBezierEpsilon) normal = {1, 0, 0};
    const double u = (1 - a - b) * c0.u + a * c1.u + b * c2.u, v = (1 - a - b) * c0.v + a * c1.v + b * c2.v;
    hits.push_back({t, normal, -1, {u, v}});
}

struct Subdivision {
    const BicubicPatch& shape;
    const BezierNet& patch;
    const Ray& ray;
    double lo, hi;
    std::vector<LocalHit>& hits;

    void finalPiece(const BezierNet& net, double u0, double u1, double v0, double v1) const {
        const Corner c00{net[0][0], u0, v0}, c03{net[0][3], u0, v1}, c33{net[3][3], u1, v1}, c30{net[3][0], u1, v0};
        triangleHit(patch, c00, c03, c33, ray, lo, hi, hits);
        triangleHit(patch, c00, c33, c30, ray, lo, hi, hits);
    }

    // Depth counts levels of halving; u is halved while depth < u_steps, v while depth < v_steps.
    void walk(const BezierNet& net, double u0, double u1, double v0, double v1, int depth) const {
        if (!mayHitNet(net, ray)) return;
        const double flatness = bezierNetFlatness(net);
        const bool flat = flatness >= 0 && flatness < shape.flatness;
        const bool splitU = depth < shape.uSteps, splitV = depth < shape.vSteps;
        if (flat || (!splitU && !splitV)) return finalPiece(net, u0, u1, v0, v1);
        const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
        if (splitU && splitV) {
            BezierNet lowU, highU, quarter[4];
            splitBezierNetInU(net, lowU, highU);
            splitBezierNetInV(lowU, quarter[0], quarter[1]);
            splitBezierNetInV(highU, quarter[2], quarter[3]);
            walk(quarter[0], u0, um, v0, vm, depth + 1);
            walk(quarter[1], u0, um, vm, v1, depth + 1);
            walk(quarter[2], um, u1, v0, vm, depth + 1);
            walk(quarter[3], um, u1, vm, v1, depth + 1);
        } else if (splitU) {
            BezierNet low, high;
            splitBezierNetInU(net, low, high);
            walk(low, u0, um, v0, v1, depth + 1);
            walk(high, um, u1, v0, v1, depth + 1);
        } else {
            BezierNet low, high;
            splitBezierNetInV(net, low, high);
            walk(low, u0, u1, v0, vm, depth + 1);
            walk(high, u0, u1, vm, v1, depth + 1);
        }
    }
};

}  // namespace

BezierNet bezierNetOf(const BicubicPatch& patch) {
    BezierNet net;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) net[i][j] = patch.points[4 * i + j];
    return net;
}

void bezierSurfacePoint(const BezierNet& net, double u, double v, glm::dvec3& point, glm::dvec3& normal) {
    // Bernstein weights of degree 3 and their derivatives.
    const auto weights = [](double t, double w[4], double dw[4]) {
        const double s = 1 - t;
        w[0] = s * s * s, w[1] = 3 * t * s * s, w[2] = 3 * t * t * s, w[3] = t * t * t;
        dw[0] = -3 * s * s, dw[1] = 3 * s * s - 6 * t * s, dw[2] = 6 * t * s - 3 * t * t, dw[3] = 3 * t * t;
    };
    double bu[4], dbu[4], bv[4], dbv[4];
    weights(u, bu, dbu);
    weights(v, bv, dbv);
    point = glm::dvec3(0.0);
    glm::dvec3 du(0.0), dv(0.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            point += bu[i] * bv[j] * net[i][j];
            du += dbu[i] * bv[j] * net[i][j];
            dv += bu[i] * dbv[j] * net[i][j];
        }
    normal = glm::cross(du, dv);
    const double n2 = glm::dot(normal, normal);
    if (n2 > kBezierEpsilon * glm::dot(du, du) * glm::dot(dv, dv)) normal /= std::sqrt(n2);
    else normal = {1, 0, 0};
}

double bezierNetFlatness(const BezierNet& net) {
    // The plane of corners (0,0), (0,3), (3,0); when the first two coincide, of (0,0), (3,3), (3,0).
    const auto apart = [](const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b) >= kCornerEpsilon; };
    const glm::dvec3& origin = net[0][0];
    glm::dvec3 second = net[0][3];
    if (!apart(origin, second)) {
        second = net[3][3];
        if (!apart(origin, second)) return -1;
    }
    const glm::dvec3& third = net[3][0];
    if (!apart(second, third)) return -1;
    const glm::dvec3 a = origin - second, b = third - second;
    glm::dvec3 n = glm::cross(a, b);
    const double n2 = glm::dot(n, n);
    if (n2 <= kBezierEpsilon * glm::dot(a, a) * glm::dot(b, b)) return -1;
    n /= std::sqrt(n2);
    double farthest = 0;
    for (const auto& row : net)
        for (const glm::dvec3& p : row) farthest = std::max(farthest, std::abs(glm::dot(p - origin, n)));
    return farthest;
}

void splitBezierNetInU(const BezierNet& net, BezierNet& low, BezierNet& high) {
    for (int j = 0; j < 4; ++j) {
        std::array<glm::dvec3, 4> column{net[0][j], net[1][j], net[2][j], net[3][j]}, a, b;
        halveCubic(column, a, b);
        for (int i = 0; i < 4; ++i) low[i][j] = a[i], high[i][j] = b[i];
    }
}

void splitBezierNetInV(const BezierNet& net, BezierNet& low, BezierNet& high) {
    for (int i = 0; i < 4; ++i) {
        const std::array<glm::dvec3, 4> row = net[i];
        halveCubic(row, low[i], high[i]);
    }
}

void bicubicPatchHits(const BicubicPatch& shape, const Ray& ray, double minDistance, double maxDistance,
                      std::vector<LocalHit>& hits) {
    const BezierNet net = bezierNetOf(shape);
    Subdivision{shape, net, ray, minDistance, maxDistance, hits}.walk(net, 0, 1, 0, 1, 0);
}

}  // namespace povtrace
