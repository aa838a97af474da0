#include "geometry/shape_hits.h"

#include "geometry/bicubic_patch_hits.h"
#include "geometry/blob_surface.h"
#include "geometry/height_field_hits.h"
#include "geometry/isosurface_hits.h"
#include "geometry/parametric_hits.h"
#include "geometry/julia_fractal_hits.h"
#include "geometry/kd_tree.h"
#include "geometry/lathe.h"
#include "geometry/ovus_hits.h"
#include "geometry/polynomial_surface.h"
#include "geometry/prism.h"
#include "geometry/roots.h"
#include "geometry/scratch_hits.h"
#include "geometry/sor.h"
#include "geometry/sphere_sweep_hits.h"
#include "geometry/statistics.h"
#include "geometry/superellipsoid_hits.h"
#include "geometry/text.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

bool cornerNormalsAgree(const SmoothTriangle& tri) {
    const auto& c = tri.corners;
    const glm::dvec3 face = glm::cross(c[0] - c[1], c[2] - c[1]);
    int front = 0, back = 0;
    for (const glm::dvec3& n : tri.normals) {
        const double side = glm::dot(face, n);
        front += side > 0.0;
        back += side < 0.0;
    }
    return front == 3 || back == 3;
}

namespace {

// POV-Ray's EPSILON: below it a direction component or determinant counts as zero.
constexpr double kEpsilon = 1e-10;

using Hits = std::vector<LocalHit>;

// Inlined: every primitive's every hit goes through it.
[[gnu::always_inline]] inline void add(Hits& hits, double t, const glm::dvec3& normal, double minDistance,
                                       double maxDistance) {
    if (t > minDistance && t < maxDistance) hits.push_back({t, normal});
}

// a t^2 + b t + c = 0, both roots (possibly equal) when real.
int solveQuadratic(double a, double b, double c, double roots[2]) {
    if (std::abs(a) < kEpsilon * kEpsilon) {
        if (std::abs(b) < kEpsilon * kEpsilon) return 0;
        roots[0] = -c / b;
        return 1;
    }
    const double discriminant = b * b - 4 * a * c;
    if (discriminant < 0) return 0;
    // The numerically stable pair: no cancellation between b and the square root.
    const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    roots[0] = q / a;
    roots[1] = q != 0 ? c / q : roots[0];
    if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
    return 2;
}

// ---- Sphere, plane, box

void sphereHits(const Sphere& s, const Ray& ray, double lo, double hi, Hits& hits) {
    const glm::dvec3 oc = ray.origin - s.center;
    double t[2];
    const int n = solveQuadratic(glm::dot(ray.direction, ray.direction), 2 * glm::dot(oc, ray.direction),
                                 glm::dot(oc, oc) - s.radius * s.radius, t);
    for (int i = 0; i < n; ++i) add(hits, t[i], (ray.at(t[i]) - s.center) / s.radius, lo, hi);
}

void planeHits(const Plane& p, const Ray& ray, double lo, double hi, Hits& hits) {
    const double slope = glm::dot(p.normal, ray.direction);
    if (std::abs(slope) < kEpsilon) return;
    add(hits, (p.distance - glm::dot(p.normal, ray.origin)) / slope, p.normal, lo, hi);
}

void boxHits(const Box& box, const Ray& ray, double lo, double hi, Hits& hits) {
    // Slabs: the ray is inside the box between the last entry and the first exit.
    double tNear = -INFINITY, tFar = INFINITY;
    int nearAxis = -1, farAxis = -1;
    double nearSign = 0, farSign = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const double d = ray.direction[axis], o = ray.origin[axis];
        if (std::abs(d) < kEpsilon) {
            if (o < box.minimum[axis] || o > box.maximum[axis]) return;
            continue;
        }
        double t1 = (box.minimum[axis] - o) / d, t2 = (box.maximum[axis] - o) / d;
        double s1 = -1, s2 = 1;  // the outward normal's sign on the face each t reaches
        if (t1 > t2) std::swap(t1, t2), std::swap(s1, s2);
        if (t1 > tNear) tNear = t1, nearAxis = axis, nearSign = s1;
        if (t2 < tFar) tFar = t2, farAxis = axis, farSign = s2;
    }
    if (tNear > tFar || nearAxis < 0 || farAxis < 0) return;
    glm::dvec3 n1(0.0), n2(0.0);
    n1[nearAxis] = nearSign;
    n2[farAxis] = farSign;
    add(hits, tNear, n1, lo, hi);
    add(hits, tFar, n2, lo, hi);
}

// ---- Cylinder and cone: a surface of radius varying linearly along the axis, with flat caps.

struct Frustum {
    glm::dvec3 base, axis;  // axis: unit
    double length, baseRadius, capRadius;
    bool open;
};

Frustum frustumOf(const glm::dvec3& base, const glm::dvec3& cap, double baseRadius, double capRadius, bool open) {
    const glm::dvec3 a = cap - base;
    const double length = glm::length(a);
    return {base, a / length, length, baseRadius, capRadius, open};
}

void frustumHits(const Frustum& f, const Ray& ray, double lo, double hi, Hits& hits) {
    // A point p at height h = dot(p - base, axis) is on the side when its distance from the axis is
    // r(h) = baseRadius + k h.
    const double k = (f.capRadius - f.baseRadius) / f.length;
    const glm::dvec3 o = ray.origin - f.base;
    const double oh = glm::dot(o, f.axis), dh = glm::dot(ray.direction, f.axis);
    const glm::dvec3 oPerp = o - oh * f.axis, dPerp = ray.direction - dh * f.axis;
    const double r0 = f.baseRadius + k * oh, dr = k * dh;  // r along the ray: r0 + dr t
    double t[2];
    const int n = solveQuadratic(glm::dot(dPerp, dPerp) - dr * dr, 2 * (glm::dot(oPerp, dPerp) - r0 * dr),
                                 glm::dot(oPerp, oPerp) - r0 * r0, t);
    for (int i = 0; i < n; ++i) {
        const double h = oh + t[i] * dh;
        if (h < 0 || h > f.length || r0 + dr * t[i] < 0) continue;
        const glm::dvec3 radial = oPerp + t[i] * dPerp;
        const double r = glm::length(radial);
        if (r == 0) continue;
        // The side's outward normal leans against the growth of the radius.
        add(hits, t[i], radial / r - k * f.axis, lo, hi);
    }
    if (f.open || std::abs(dh) < kEpsilon) return;
    for (int end = 0; end < 2; ++end) {
        const double h = end == 0 ? 0.0 : f.length;
        const double radius = end == 0 ? f.baseRadius : f.capRadius;
        const double tc = (h - oh) / dh;
        const glm::dvec3 radial = oPerp + tc * dPerp;
        if (glm::dot(radial, radial) <= radius * radius) add(hits, tc, end == 0 ? -f.axis : f.axis, lo, hi);
    }
}

bool frustumInside(const Frustum& f, const glm::dvec3& p) {
    const glm::dvec3 o = p - f.base;
    const double h = glm::dot(o, f.axis);
    if (h <= 0 || h >= f.length) return false;
    const double r = f.baseRadius + (f.capRadius - f.baseRadius) * h / f.length;
    const glm::dvec3 radial = o - h * f.axis;
    return glm::dot(radial, radial) < r * r;
}

// ---- Disc, torus

void discHits(const Disc& d, const Ray& ray, double lo, double hi, Hits& hits) {
    const double slope = glm::dot(d.normal, ray.direction);
    if (std::abs(slope) < kEpsilon) return;
    const double t = glm::dot(d.center - ray.origin, d.normal) / slope;
    const glm::dvec3 r = ray.at(t) - d.center;
    const double r2 = glm::dot(r, r);
    if (r2 <= d.radius * d.radius && r2 >= d.holeRadius * d.holeRadius) add(hits, t, d.normal, lo, hi);
}

void torusHits(const Torus& torus, const Ray& ray, double lo, double hi, Hits& hits) {
    // (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2), a quartic in t.
    const double R2 = torus.majorRadius * torus.majorRadius, r2 = torus.minorRadius * torus.minorRadius;
    const glm::dvec3 o = ray.origin, d = ray.direction;
    const double dd = glm::dot(d, d), od = glm::dot(o, d), oo = glm::dot(o, o);
    const double k = oo + R2 - r2;
    const double dxz = d.x * d.x + d.z * d.z, odxz = o.x * d.x + o.z * d.z, oxz = o.x * o.x + o.z * o.z;
    const std::vector<double> c{k * k - 4 * R2 * oxz, 4 * k * od - 8 * R2 * odxz, 2 * dd * k + 4 * od * od - 4 * R2 * dxz,
                                4 * dd * od, dd * dd};
    // The roots lie within the torus's bounding sphere along the ray.
    const double reach = torus.majorRadius + torus.minorRadius;
    double span[2];
    if (solveQuadratic(dd, 2 * od, oo - reach * reach * 1.0001, span) < 2) return;
    const double from = std::max(lo, span[0]), to = std::min(hi, span[1]);
    if (from >= to) return;
    for (double t : polynomialRoots(c, from, to)) {
        const glm::dvec3 p = ray.at(t);
        const double rho = std::sqrt(p.x * p.x + p.z * p.z);
        if (rho == 0) continue;
        const glm::dvec3 center(p.x * torus.majorRadius / rho, 0, p.z * torus.majorRadius / rho);
        add(hits, t, p - center, lo, hi);
    }
}

bool torusInside(const Torus& torus, const glm::dvec3& p) {
    const double rho = std::sqrt(p.x * p.x + p.z * p.z) - torus.majorRadius;
    return rho * rho + p.y * p.y < torus.minorRadius * torus.minorRadius;
}

// ---- Triangles, polygons, meshes

// POV-Ray's triangle normal: (C - A) x (B - A).
glm::dvec3 triangleNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return glm::cross(c - a, b - a);
}

// Möller-Trumbore: the hit's distance and barycentric (u, v) of corners b and c.
bool triangleHit(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const Ray& ray, double& t,
                 double& u, double& v) {
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, p);
    // |det| against kEpsilon |d| |e1| |e2|, squared: no square roots.
    if (det * det < kEpsilon * kEpsilon * glm::dot(ray.direction, ray.direction) * glm::dot(e1, e1) * glm::dot(e2, e2))
        return false;
    const glm::dvec3 s = ray.origin - a;
    u = glm::dot(s, p) / det;
    if (u < 0 || u > 1) return false;
    const glm::dvec3 q = glm::cross(s, e1);
    v = glm::dot(ray.direction, q) / det;
    if (v < 0 || u + v > 1) return false;
    t = glm::dot(e2, q) / det;
    return true;
}

void triangleHits(const Triangle& tri, const Ray& ray, double lo, double hi, Hits& hits) {
    const auto& c = tri.corners;
    double t, u, v;
    if (triangleHit(c[0], c[1], c[2], ray, t, u, v)) add(hits, t, triangleNormal(c[0], c[1], c[2]), lo, hi);
}

void smoothTriangleHits(const SmoothTriangle& tri, const Ray& ray, double lo, double hi, Hits& hits) {
    const auto& c = tri.corners;
    const auto& n = tri.normals;
    double t, u, v;
    if (!cornerNormalsAgree(tri) || !triangleHit(c[0], c[1], c[2], ray, t, u, v)) return;
    glm::dvec3 normal = (1 - u - v) * n[0] + u * n[1] + v * n[2];
    if (glm::dot(normal, normal) == 0) normal = triangleNormal(c[0], c[1], c[2]);
    add(hits, t, normal, lo, hi);
}

void polygonHits(const Polygon& polygon, const Ray& ray, double lo, double hi, Hits& hits) {
    const auto& pts = polygon.points;
    // The plane through the points: Newell's normal is robust for any simple outline.
    glm::dvec3 normal(0.0);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) normal += glm::cross(pts[i], pts[i + 1]);
    if (glm::dot(normal, normal) == 0) return;
    normal = glm::normalize(normal);
    const double slope = glm::dot(normal, ray.direction);
    if (std::abs(slope) < kEpsilon) return;
    const double t = glm::dot(pts[0] - ray.origin, normal) / slope;
    const glm::dvec3 p = ray.at(t);
    // Even-odd rule in the plane's dominant projection: loops inside loops are holes.
    int drop = 0;
    for (int axis = 1; axis < 3; ++axis)
        if (std::abs(normal[axis]) > std::abs(normal[drop])) drop = axis;
    const int i0 = drop == 0 ? 1 : 0, i1 = drop == 2 ? 1 : 2;
    bool inside = false;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const glm::dvec3 &a = pts[i], &b = pts[i + 1];
        if ((a[i1] > p[i1]) != (b[i1] > p[i1])) {
            const double x = a[i0] + (p[i1] - a[i1]) * (b[i0] - a[i0]) / (b[i1] - a[i1]);
            if (x > p[i0]) inside = !inside;
        }
    }
    if (inside) add(hits, t, normal, lo, hi);
}

// Where the ray crosses triangle `index` within (lo, hi), at (u, v) across it.
bool meshTriangleCrossing(const MeshData& data, std::uint32_t index, const Ray& ray, double lo, double hi, double& t,
                          double& u, double& v) {
    const MeshTriangle& tri = data.triangles[index];
    const bool hit = triangleHit(data.vertices[tri.vertices[0]], data.vertices[tri.vertices[1]],
                                 data.vertices[tri.vertices[2]], ray, t, u, v) &&
                     t > lo && t < hi;
    threadStatistics().countTest(Extra::MeshTriangle, hit);
    return hit;
}

glm::dvec3 meshTriangleNormal(const MeshData& data, std::uint32_t index, double u, double v) {
    const MeshTriangle& tri = data.triangles[index];
    glm::dvec3 normal = triangleNormal(data.vertices[tri.vertices[0]], data.vertices[tri.vertices[1]],
                                       data.vertices[tri.vertices[2]]);
    if (tri.smooth()) {
        const glm::dvec3 smooth = (1 - u - v) * data.normals[tri.normals[0]] + u * data.normals[tri.normals[1]] +
                                  v * data.normals[tri.normals[2]];
        if (glm::dot(smooth, smooth) > 0) normal = smooth;
    }
    return normal;
}

void meshTriangleHit(const MeshData& data, std::uint32_t index, const Ray& ray, double lo, double hi, Hits& hits) {
    double t, u, v;
    if (meshTriangleCrossing(data, index, ray, lo, hi, t, u, v))
        hits.push_back({t, meshTriangleNormal(data, index, u, v), int(index)});
}

// The nearest crossing only: the tree's walk stops at the first cell beyond it, and only that
// triangle's normal is worked out. Of crossings at the same distance the first found is kept, as
// the first of the list of every hit would be.
bool meshNearestHit(const Mesh& mesh, const Ray& ray, double lo, double hi, LocalHit& nearest) {
    const MeshData& data = *mesh.data;
    double bestT = hi, bestU = 0, bestV = 0;
    std::int64_t best = -1;
    auto test = [&](std::uint32_t i) {
        double t, u, v;
        if (meshTriangleCrossing(data, i, ray, lo, bestT, t, u, v)) bestT = t, bestU = u, bestV = v, best = i;
    };
    if (data.triangleTree) {
        double limit = hi;
        data.triangleTree->forEachCandidate(ray, limit, [&](std::uint32_t i, double& maxDistance) {
            test(i);
            if (best >= 0) maxDistance = bestT;
            return true;
        });
    } else {
        for (std::uint32_t i = 0; i < data.triangles.size(); ++i) test(i);
    }
    if (best < 0) return false;
    nearest = {bestT, meshTriangleNormal(data, std::uint32_t(best), bestU, bestV), int(best)};
    return true;
}

void meshHits(const Mesh& mesh, const Ray& ray, double lo, double hi, Hits& hits) {
    const MeshData& data = *mesh.data;
    if (!data.triangleTree) {
        for (std::uint32_t i = 0; i < data.triangles.size(); ++i) meshTriangleHit(data, i, ray, lo, hi, hits);
        return;
    }
    // Every hit is wanted (CSG and inside tests count them), so the walk's limit stays at hi.
    double limit = hi;
    data.triangleTree->forEachCandidate(ray, limit, [&](std::uint32_t i, double&) {
        meshTriangleHit(data, i, ray, lo, hi, hits);
        return true;
    });
}

bool meshInside(const Mesh& mesh, const glm::dvec3& p) {
    if (!mesh.insideVector) return false;
    // A ray from the point along inside_vector crosses a closed surface an odd number of times.
    Hits crossings;
    meshHits(mesh, Ray{p, *mesh.insideVector}, 0.0, INFINITY, crossings);
    return crossings.size() % 2 == 1;
}

// ---- Quadric

double quadricValue(const Quadric& q, const glm::dvec3& p) {
    return q.squares.x * p.x * p.x + q.squares.y * p.y * p.y + q.squares.z * p.z * p.z + q.mixed.x * p.x * p.y +
           q.mixed.y * p.x * p.z + q.mixed.z * p.y * p.z + glm::dot(q.linear, p) + q.constant;
}

glm::dvec3 quadricGradient(const Quadric& q, const glm::dvec3& p) {
    return {2 * q.squares.x * p.x + q.mixed.x * p.y + q.mixed.y * p.z + q.linear.x,
            2 * q.squares.y * p.y + q.mixed.x * p.x + q.mixed.z * p.z + q.linear.y,
            2 * q.squares.z * p.z + q.mixed.y * p.x + q.mixed.z * p.y + q.linear.z};
}

void quadricHits(const Quadric& q, const Ray& ray, double lo, double hi, Hits& hits) {
    const glm::dvec3 o = ray.origin, d = ray.direction;
    const double a = q.squares.x * d.x * d.x + q.squares.y * d.y * d.y + q.squares.z * d.z * d.z +
                     q.mixed.x * d.x * d.y + q.mixed.y * d.x * d.z + q.mixed.z * d.y * d.z;
    const double b = glm::dot(quadricGradient(q, o), d);
    const double c = quadricValue(q, o);
    double t[2];
    const int n = solveQuadratic(a, b, c, t);
    for (int i = 0; i < n; ++i) add(hits, t[i], quadricGradient(q, ray.at(t[i])), lo, hi);
}

}  // namespace

std::shared_ptr<const KdTree> buildTriangleTree(const MeshData& mesh) {
    // Below this many triangles testing them all is as quick as walking a tree.
    constexpr std::size_t kFewTriangles = 16;
    if (mesh.triangles.size() < kFewTriangles) return nullptr;
    return std::make_shared<const KdTree>(mesh.triangles.size(), [&mesh](std::size_t i) {
        const MeshTriangle& tri = mesh.triangles[i];
        const glm::dvec3 &a = mesh.vertices[tri.vertices[0]], &b = mesh.vertices[tri.vertices[1]],
                         &c = mesh.vertices[tri.vertices[2]];
        const glm::dvec3 low = glm::min(a, glm::min(b, c)), high = glm::max(a, glm::max(b, c));
        // A margin for the rounding of the hit test, which may find a hit a hair outside the corners.
        const glm::dvec3 margin = 1e-9 * (glm::abs(low) + glm::abs(high)) + 1e-12;
        return BoundingBox{low - margin, high + margin};
    });
}

bool hasSurface(const Shape& shape) {
    if (const auto* isosurface = std::get_if<Isosurface>(&shape)) return isosurfaceDrawable(*isosurface);
    if (const auto* parametric = std::get_if<Parametric>(&shape)) return parametricDrawable(*parametric);
    // Every other primitive has one; CSG is intersect.h's business.
    return !std::holds_alternative<Csg>(shape);
}

namespace {

// One overload per primitive (CSG, which has none, gives no hits here). std::visit makes this one
// indexed jump rather than a chain of type tests.
struct HitsOf {
    const Ray& ray;
    double lo, hi;
    Hits& hits;
    void operator()(const Sphere& s) const { sphereHits(s, ray, lo, hi, hits); }
    void operator()(const Plane& s) const { planeHits(s, ray, lo, hi, hits); }
    void operator()(const Box& s) const { boxHits(s, ray, lo, hi, hits); }
    void operator()(const Cylinder& s) const {
        frustumHits(frustumOf(s.base, s.cap, s.radius, s.radius, s.open), ray, lo, hi, hits);
    }
    void operator()(const Cone& s) const {
        frustumHits(frustumOf(s.base, s.cap, s.baseRadius, s.capRadius, s.open), ray, lo, hi, hits);
    }
    void operator()(const Disc& s) const { discHits(s, ray, lo, hi, hits); }
    void operator()(const Torus& s) const { torusHits(s, ray, lo, hi, hits); }
    void operator()(const Triangle& s) const { triangleHits(s, ray, lo, hi, hits); }
    void operator()(const SmoothTriangle& s) const { smoothTriangleHits(s, ray, lo, hi, hits); }
    void operator()(const Polygon& s) const { polygonHits(s, ray, lo, hi, hits); }
    void operator()(const Quadric& s) const { quadricHits(s, ray, lo, hi, hits); }
    void operator()(const Mesh& s) const { meshHits(s, ray, lo, hi, hits); }
    void operator()(const HeightField& s) const { heightFieldHits(s, ray, lo, hi, hits); }
    void operator()(const Lathe& s) const { latheHits(s, ray, lo, hi, hits); }
    void operator()(const Sor& s) const { sorHits(s, ray, lo, hi, hits); }
    void operator()(const Prism& s) const { prismHits(s, ray, lo, hi, hits); }
    void operator()(const Text& s) const { textHits(s, ray, lo, hi, hits); }
    void operator()(const Polynomial& s) const { polynomialHits(s, ray, lo, hi, hits); }
    void operator()(const Blob& s) const { blobHits(s, ray, lo, hi, hits); }
    void operator()(const Superellipsoid& s) const { superellipsoidHits(s, ray, lo, hi, hits); }
    void operator()(const JuliaFractal& s) const { juliaFractalHits(s, ray, lo, hi, hits); }
    void operator()(const Isosurface& s) const { isosurfaceHits(s, ray, lo, hi, hits); }
    void operator()(const Parametric& s) const { parametricHits(s, ray, lo, hi, hits); }
    void operator()(const BicubicPatch& s) const { bicubicPatchHits(s, ray, lo, hi, hits); }
    void operator()(const Ovus& s) const { ovusHits(s, ray, lo, hi, hits); }
    void operator()(const SphereSweep& s) const { sphereSweepHits(s, ray, lo, hi, hits); }
    template <typename Other>
    void operator()(const Other&) const {}
};

}  // namespace

void shapeHits(const Shape& shape, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    const std::size_t before = hits.size();
    std::visit(HitsOf{ray, lo, hi, hits}, shape);
    threadStatistics().countTest(shape, hits.size() > before);
}

namespace {

// The nearest hit straight away for the shapes that can tell it without listing every hit (the
// commonest ones, spheres and planes, and the ones with a tree inside); the others list their hits
// and the first of the nearest is taken, as shapeHits would order them.
struct NearestOf {
    const Ray& ray;
    double lo, hi;
    LocalHit& nearest;

    bool operator()(const Sphere& s) const {
        const glm::dvec3 oc = ray.origin - s.center;
        double t[2];
        const int n = solveQuadratic(glm::dot(ray.direction, ray.direction), 2 * glm::dot(oc, ray.direction),
                                     glm::dot(oc, oc) - s.radius * s.radius, t);
        for (int i = 0; i < n; ++i) {  // the roots come nearer first
            if (t[i] > lo && t[i] < hi) {
                nearest = {t[i], (ray.at(t[i]) - s.center) / s.radius};
                return true;
            }
        }
        return false;
    }
    bool operator()(const Mesh& mesh) const { return meshNearestHit(mesh, ray, lo, hi, nearest); }
    bool operator()(const HeightField& field) const { return heightFieldNearestHit(field, ray, lo, hi, nearest); }
    template <typename Other>
    bool operator()(const Other& shape) const {
        ScratchHits<LocalHit> hits;
        HitsOf{ray, lo, hi, *hits}(shape);
        if (hits->empty()) return false;
        nearest = *std::min_element(hits->begin(), hits->end(),
                                    [](const LocalHit& a, const LocalHit& b) { return a.distance < b.distance; });
        return true;
    }
};

}  // namespace

bool shapeNearestHit(const Shape& shape, const Ray& ray, double lo, double hi, LocalHit& nearest) {
    const bool hit = std::visit(NearestOf{ray, lo, hi, nearest}, shape);
    threadStatistics().countTest(shape, hit);
    return hit;
}

namespace {

struct InsideOf {
    const glm::dvec3& p;
    bool operator()(const Sphere& s) const {
        const glm::dvec3 d = p - s.center;
        return glm::dot(d, d) < s.radius * s.radius;
    }
    // POV-Ray counts the plane itself as inside, within its EPSILON.
    bool operator()(const Plane& s) const { return glm::dot(s.normal, p) - s.distance < kEpsilon; }
    bool operator()(const Box& s) const {
        return glm::all(glm::greaterThanEqual(p, s.minimum)) && glm::all(glm::lessThanEqual(p, s.maximum));
    }
    bool operator()(const Cylinder& s) const { return frustumInside(frustumOf(s.base, s.cap, s.radius, s.radius, s.open), p); }
    bool operator()(const Cone& s) const {
        return frustumInside(frustumOf(s.base, s.cap, s.baseRadius, s.capRadius, s.open), p);
    }
    // A disc's inside is the half-space behind it, whatever its radius, as POV-Ray has it.
    bool operator()(const Disc& s) const { return glm::dot(p - s.center, s.normal) < 0; }
    bool operator()(const Torus& s) const { return torusInside(s, p); }
    bool operator()(const Quadric& s) const { return quadricValue(s, p) < 0; }
    bool operator()(const Mesh& s) const { return meshInside(s, p); }
    bool operator()(const HeightField& s) const { return heightFieldInside(s, p); }
    bool operator()(const Lathe& s) const { return latheInside(s, p); }
    bool operator()(const Sor& s) const { return sorInside(s, p); }
    bool operator()(const Prism& s) const { return prismInside(s, p); }
    bool operator()(const Text& s) const { return textInside(s, p); }
    bool operator()(const Polynomial& s) const { return polynomialInside(s, p); }
    bool operator()(const Blob& s) const { return blobInside(s, p); }
    bool operator()(const Superellipsoid& s) const { return superellipsoidInside(s, p); }
    bool operator()(const JuliaFractal& s) const { return juliaFractalInside(s, p); }
    bool operator()(const Isosurface& s) const { return isosurfaceInside(s, p); }
    bool operator()(const Ovus& s) const { return ovusInside(s, p); }
    bool operator()(const SphereSweep& s) const { return sphereSweepInside(s, p); }
    template <typename Other>
    bool operator()(const Other&) const { return false; }
};

}  // namespace

bool shapeInside(const Shape& shape, const glm::dvec3& p) { return std::visit(InsideOf{p}, shape); }

}  // namespace povtrace
