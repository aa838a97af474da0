#include "geometry/bounds.h"

#include "geometry/blob_surface.h"
#include "geometry/height_field_hits.h"
#include "geometry/julia_fractal_hits.h"
#include "geometry/lathe.h"
#include "geometry/prism.h"
#include "geometry/sor.h"
#include "geometry/text.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;
constexpr double kSmallTolerance = 1e-3;  // POV-Ray's SMALL_TOLERANCE: the thickness of flat shapes' boxes

}  // namespace

Transform coordinateFrame(const glm::dvec3& origin, glm::dvec3 up, double radius, double length) {
    glm::dvec3 axis;
    if (std::abs(up.z) > 1.0 - kEpsilon) {
        axis = {1, 0, 0};
        up.z = up.z < 0 ? -1.0 : 1.0;
    } else {
        axis = glm::normalize(glm::dvec3(-up.y, up.x, 0));
    }
    const double angle = std::acos(std::clamp(up.z, -1.0, 1.0));
    const double c = std::cos(angle), s = std::sin(angle), k = 1 - c;
    const double x = axis.x, y = axis.y, z = axis.z;
    // The rotation by `angle` about `axis` (columns are the images of the unit vectors).
    glm::dmat4 rotation(1.0);
    rotation[0] = glm::dvec4(x * x + c * (1 - x * x), x * y * k + z * s, x * z * k - y * s, 0);
    rotation[1] = glm::dvec4(x * y * k - z * s, y * y + c * (1 - y * y), y * z * k + x * s, 0);
    rotation[2] = glm::dvec4(x * z * k + y * s, y * z * k - x * s, z * z + c * (1 - z * z), 0);
    Transform r{rotation, glm::transpose(rotation)};
    return Transform::scaling({radius, radius, length}).then(r).then(Transform::translation(origin));
}

namespace {

struct Box3 {
    glm::dvec3 lo{INFINITY}, hi{-INFINITY};
    void include(const glm::dvec3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
    void include(const Box3& b) { lo = glm::min(lo, b.lo), hi = glm::max(hi, b.hi); }
    bool empty() const { return lo.x > hi.x; }
};

Box3 unbounded() { return {glm::dvec3(-kUnboundedExtent), glm::dvec3(kUnboundedExtent)}; }

bool isUnbounded(const Box3& b) {
    for (int i = 0; i < 3; ++i)
        if (b.lo[i] <= -kUnboundedExtent || b.hi[i] >= kUnboundedExtent) return true;
    return false;
}

// The box around the 8 corners of `box` moved by `transform`, as POV-Ray's Recompute_BBox.
Box3 transformed(const Box3& box, const Transform& transform) {
    if (isUnbounded(box)) return unbounded();
    Box3 result;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                           (corner & 4) ? box.hi.z : box.lo.z);
        result.include(transform.point(p));
    }
    return result;
}

Box3 pointsBox(const std::vector<glm::dvec3>& points, const Transform& t) {
    Box3 box;
    for (const glm::dvec3& p : points) box.include(t.point(p));
    return box;
}

bool isSimilarity(const Transform& t) {
    const glm::dmat3 m(t.matrix);
    const double sx = glm::length(m[0]), sy = glm::length(m[1]), sz = glm::length(m[2]);
    const double tolerance = 1e-9 * std::max({sx, sy, sz});
    return std::abs(sx - sy) < tolerance && std::abs(sx - sz) < tolerance && std::abs(glm::dot(m[0], m[1])) < tolerance &&
           std::abs(glm::dot(m[0], m[2])) < tolerance && std::abs(glm::dot(m[1], m[2])) < tolerance;
}

Box3 frustumBox(const glm::dvec3& base, const glm::dvec3& cap, double baseRadius, double capRadius, const Transform& t) {
    glm::dvec3 a = cap - base;
    const double length = glm::length(a);
    a /= length;
    if (std::abs(capRadius - baseRadius) < kEpsilon) {
        return transformed({glm::dvec3(-1, -1, 0), glm::dvec3(1, 1, 1)}, coordinateFrame(base, a, baseRadius, length).then(t));
    }
    // A cone is the part from `dist` to 1 of a unit cone with its tip at the origin, as POV-Ray keeps it.
    glm::dvec3 small = base, large = cap;
    double smallRadius = baseRadius, largeRadius = capRadius;
    if (largeRadius < smallRadius) std::swap(small, large), std::swap(smallRadius, largeRadius), a = -a;
    const double toTip = smallRadius * length / (largeRadius - smallRadius);
    const double dist = toTip / (length + toTip);
    const Transform frame = coordinateFrame(small - a * toTip, a, largeRadius, length + toTip);
    return transformed({glm::dvec3(-1, -1, dist), glm::dvec3(1, 1, 1)}, frame.then(t));
}

Box3 containerBox(const Container& c) {
    if (c.sphere) return {c.center - c.radius, c.center + c.radius};
    return {glm::min(c.corner1, c.corner2), glm::max(c.corner1, c.corner2)};
}

// A body of revolution about y, as POV-Ray boxes it.
Box3 revolutionBox(const RevolutionExtent& e) {
    return {glm::dvec3(-e.radius, e.low, -e.radius), glm::dvec3(e.radius, e.high, e.radius)};
}

Box3 shapeBox(const Shape& shape, const Transform& t);

struct PlaneCut {
    int axis;
    bool positive;
    double distance;
};

// A plane whose world normal lies along an axis bounds an intersection on that side.
std::optional<PlaneCut> planeCut(const SceneObject& child, const Transform& t) {
    const auto* plane = std::get_if<Plane>(&child.shape);
    if (!plane || child.inverse) return std::nullopt;
    const glm::dvec3 normal = glm::normalize(t.normal(plane->normal));
    const double distance = glm::dot(normal, t.point(plane->normal * plane->distance));
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(std::abs(normal[axis]) - 1.0) < kEpsilon) return PlaneCut{axis, normal[axis] > 0, distance};
    }
    return std::nullopt;
}

Box3 objectBox(const SceneObject& object, const Transform& parent);

// A poly has no box of its own: POV-Ray gives it its first clipped_by object's, and narrows that, as
// it narrows every object's (which bounds.cpp does not do yet for the others), to the boxes of its
// clipped_by and bounded_by objects that are not inverted.
Box3 polynomialBox(const SceneObject& object, const Transform& t) {
    Box3 box = object.clippedBy.empty() ? unbounded() : objectBox(object.clippedBy.front(), t);
    auto narrow = [&](const SceneObject& limit) {
        if (limit.inverse) return;
        const Box3 b = objectBox(limit, t);
        box.lo = glm::max(box.lo, b.lo);
        box.hi = glm::min(box.hi, b.hi);
    };
    for (const SceneObject& bound : object.boundedBy) narrow(bound);
    for (const SceneObject& clip : object.clippedBy) narrow(clip);
    return box;
}

Box3 objectBox(const SceneObject& object, const Transform& parent) {
    const Transform t = object.transform.then(parent);
    const auto* csg = std::get_if<Csg>(&object.shape);
    if (std::holds_alternative<Polynomial>(object.shape)) return polynomialBox(object, t);
    if (!csg) return shapeBox(object.shape, t);
    if (csg->children.empty()) return unbounded();
    if (csg->kind == CsgKind::Union || csg->kind == CsgKind::Merge) {
        Box3 box;
        for (const SceneObject& child : csg->children) {
            const Box3 b = objectBox(child, t);
            if (isUnbounded(b)) return unbounded();
            box.include(b);
        }
        return box;
    }
    if (csg->kind == CsgKind::Difference) return objectBox(csg->children.front(), t);
    Box3 box = unbounded();
    for (const SceneObject& child : csg->children) {
        if (child.inverse) continue;
        if (const auto cut = planeCut(child, child.transform.then(t))) {
            if (cut->positive) box.hi[cut->axis] = std::min(box.hi[cut->axis], cut->distance);
            else box.lo[cut->axis] = std::max(box.lo[cut->axis], -cut->distance);
            continue;
        }
        const Box3 b = objectBox(child, t);
        if (isUnbounded(b)) continue;
        box.lo = glm::max(box.lo, b.lo);
        box.hi = glm::min(box.hi, b.hi);
    }
    return box;
}

// POV-Ray's blob box: around a sphere about each element of positive strength. An element with a
// frame of its own gets as radius the largest side of the box around its frame's image of the cube
// [0, r]^3, which overestimates any turned one.
Box3 blobBox(const BlobField& field) {
    Box3 box;
    for (const BlobElement& e : field.elements) {
        if (e.c[2] <= 0.0) continue;
        glm::dvec3 center = e.center;
        double r2 = e.radiusSquared;
        if (e.kind == BlobElement::Kind::BaseHemisphere) center = glm::dvec3(0.0);
        if (e.kind == BlobElement::Kind::ApexHemisphere) center = {0, 0, e.length};
        if (e.kind == BlobElement::Kind::Cylinder) {
            center = {0, 0, 0.5 * e.length};
            r2 = e.radiusSquared + 0.25 * e.length * e.length;
        }
        if (e.kind != BlobElement::Kind::Sphere) {
            const double r = std::sqrt(r2);
            center = e.frame.point(center);
            const Box3 cube = transformed({glm::dvec3(0.0), glm::dvec3(r)}, e.frame);
            const glm::dvec3 size = cube.hi - cube.lo;
            const double side = std::max({std::abs(size.x), std::abs(size.y), std::abs(size.z)});
            r2 = side * side + kEpsilon;
        }
        const double radius = std::sqrt(r2);
        box.include(Box3{center - radius, center + radius});
    }
    return box;
}

Box3 shapeBox(const Shape& shape, const Transform& t) {
    if (const auto* s = std::get_if<Sphere>(&shape)) {
        if (isSimilarity(t)) {
            const double scale = glm::length(glm::dvec3(t.matrix[0]));
            const glm::dvec3 c = t.point(s->center);
            return {c - s->radius * scale, c + s->radius * scale};
        }
        return transformed({s->center - s->radius, s->center + s->radius}, t);
    }
    if (std::holds_alternative<Plane>(shape)) return unbounded();
    if (const auto* s = std::get_if<Box>(&shape)) return transformed({s->minimum, s->maximum}, t);
    if (const auto* s = std::get_if<Cylinder>(&shape)) return frustumBox(s->base, s->cap, s->radius, s->radius, t);
    if (const auto* s = std::get_if<Cone>(&shape)) return frustumBox(s->base, s->cap, s->baseRadius, s->capRadius, t);
    if (const auto* s = std::get_if<Disc>(&shape)) {
        const Box3 flat{glm::dvec3(-s->radius, -s->radius, -kSmallTolerance), glm::dvec3(s->radius, s->radius, kSmallTolerance)};
        return transformed(flat, coordinateFrame(s->center, s->normal, 1.0, 1.0).then(t));
    }
    if (const auto* s = std::get_if<Torus>(&shape)) {
        const double outer = s->majorRadius + s->minorRadius;
        return transformed({glm::dvec3(-outer, -s->minorRadius, -outer), glm::dvec3(outer, s->minorRadius, outer)}, t);
    }
    // Triangles move their corners: the box is tight around them, padded by POV-Ray's EPSILON.
    auto padded = [](Box3 b) { return Box3{b.lo - kEpsilon, b.hi + kEpsilon}; };
    if (const auto* s = std::get_if<Triangle>(&shape))
        return padded(pointsBox({s->corners.begin(), s->corners.end()}, t));
    if (const auto* s = std::get_if<SmoothTriangle>(&shape))
        return padded(pointsBox({s->corners.begin(), s->corners.end()}, t));
    if (const auto* s = std::get_if<Polygon>(&shape)) {
        Box3 box = pointsBox(s->points, t);
        // Flat along an axis, POV-Ray gives it SMALL_TOLERANCE of thickness.
        for (int axis = 0; axis < 3; ++axis)
            if (box.hi[axis] - box.lo[axis] < kEpsilon) box.lo[axis] -= kSmallTolerance, box.hi[axis] += kSmallTolerance;
        return box;
    }
    if (const auto* s = std::get_if<Mesh>(&shape)) return transformed(pointsBox(s->data->vertices, Transform{}), t);
    if (const auto* s = std::get_if<BicubicPatch>(&shape)) return pointsBox({s->points.begin(), s->points.end()}, t);
    if (const auto* s = std::get_if<Quadric>(&shape)) {
        // An ellipsoid along the axes is bounded; POV-Ray leaves other quadrics unbounded.
        const glm::dvec3 a = s->squares;
        if (s->mixed != glm::dvec3(0.0) || a.x <= 0 || a.y <= 0 || a.z <= 0) return unbounded();
        const glm::dvec3 center = -s->linear / (2.0 * a);
        const double k = glm::dot(s->linear * s->linear, 1.0 / (4.0 * a)) - s->constant;
        if (k <= 0) return unbounded();
        const glm::dvec3 half = glm::sqrt(k / a);
        return transformed({center - half, center + half}, t);
    }
    if (const auto* s = std::get_if<Prism>(&shape)) {
        const PrismExtent e = prismExtent(*s);
        return transformed({e.low, e.high}, t);
    }
    if (const auto* s = std::get_if<Lathe>(&shape)) return transformed(revolutionBox(latheExtent(*s)), t);
    if (const auto* s = std::get_if<Sor>(&shape)) return transformed(revolutionBox(sorExtent(*s)), t);
    if (std::holds_alternative<Superellipsoid>(shape)) return transformed({glm::dvec3(-1.0001), glm::dvec3(1.0001)}, t);
    if (const auto* s = std::get_if<Blob>(&shape)) return transformed(blobBox(s->field ? *s->field : blobField(*s)), t);
    if (const auto* s = std::get_if<Ovus>(&shape)) {
        const double r = std::max(s->bottomRadius, s->topRadius);
        return transformed({glm::dvec3(-r, -s->bottomRadius, -r), glm::dvec3(r, s->bottomRadius + s->topRadius, r)}, t);
    }
    if (const auto* s = std::get_if<SphereSweep>(&shape)) {
        Box3 box;
        // A Catmull-Rom spline may swing beyond its spheres: POV-Ray gives it twice their radii.
        const double reach = s->kind == SweepKind::CubicSpline ? 2.0 : 1.0;
        for (const auto& sphere : s->spheres)
            box.include(Box3{sphere.center - reach * sphere.radius, sphere.center + reach * sphere.radius});
        return transformed(box, t);
    }
    if (const auto* s = std::get_if<Isosurface>(&shape)) return transformed(containerBox(s->containedBy), t);
    if (const auto* s = std::get_if<Parametric>(&shape)) return transformed(containerBox(s->containedBy), t);
    if (const auto* s = std::get_if<JuliaFractal>(&shape)) {
        const double r = juliaBoundingRadius(*s);
        return transformed({glm::dvec3(-r), glm::dvec3(r)}, t);
    }
    if (const auto* s = std::get_if<HeightField>(&shape)) {
        const BoundingBox box = heightFieldBox(*s);
        return transformed({box.minimum, box.maximum}, t);
    }
    if (const auto* s = std::get_if<Text>(&shape)) {
        if (!s->layout) return transformed({glm::dvec3(0.0), glm::dvec3(double(s->text.size()), 1.0, s->thickness)}, t);
        const BoundingBox box = textBounds(*s->layout, t);
        return {box.minimum, box.maximum};
    }
    return unbounded();
}

}  // namespace

BoundingBox bounds(const SceneObject& object) {
    const Box3 box = objectBox(object, Transform{});
    if (box.empty() || isUnbounded(box)) {
        const Box3 u = isUnbounded(box) ? box : unbounded();
        // Planes may have cut an unbounded intersection: those sides are kept.
        return {glm::max(u.lo, glm::dvec3(-kUnboundedExtent)), glm::min(u.hi, glm::dvec3(kUnboundedExtent))};
    }
    // POV-Ray keeps a single-precision corner and size; the far corner is their single-precision sum.
    BoundingBox result;
    for (int i = 0; i < 3; ++i) {
        // What POV-Ray's own arithmetic leaves exactly zero, ours may leave as rounding dust.
        auto clean = [](double v) { return std::abs(v) < 1e-14 ? 0.0 : v; };
        const double lo = clean(box.lo[i]), hi = clean(box.hi[i]);
        const float corner = float(lo);
        const float size = float(hi - lo);
        result.minimum[i] = corner;
        result.maximum[i] = float(corner + size);
    }
    return result;
}

}  // namespace povtrace
