#include "geometry/surface_uv.h"


#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

// A mesh triangle given no uv_vectors has <0, 0> at every corner, as in POV-Ray.
constexpr glm::dvec2 kDefaultTriangleUv{0.0};

// The box's six faces, in the order of the axis (x, y, z) and then the minimum before the maximum:
// u = offset.u + scale.u * point[axis.u], and the same for v, with the point measured from the box's
// minimum in units of its size. The faces seen from outside are not mirrored.
struct FaceLayout {
    int uAxis;
    double uOffset, uScale;
    int vAxis;
    double vOffset, vScale;
};
constexpr std::array<FaceLayout, 6> kBoxFaces{{
    {2, 0.0, 0.25, 1, 1.0 / 3.0, 1.0 / 3.0},    // x minimum
    {2, 0.75, -0.25, 1, 1.0 / 3.0, 1.0 / 3.0},  // x maximum
    {0, 0.25, 0.25, 2, 0.0, 1.0 / 3.0},         // y minimum
    {0, 0.25, 0.25, 2, 1.0, -1.0 / 3.0},        // y maximum
    {0, 1.0, -0.25, 1, 1.0 / 3.0, 1.0 / 3.0},   // z minimum
    {0, 0.25, 0.25, 1, 1.0 / 3.0, 1.0 / 3.0},   // z maximum
}};

}  // namespace

glm::dvec2 meshUv(const MeshData& mesh, const MeshTriangle& triangle, const glm::dvec3& point) {
    const auto& v = triangle.vertices;
    const glm::dvec3 a = mesh.vertices[std::size_t(v[0])], b = mesh.vertices[std::size_t(v[1])],
                     c = mesh.vertices[std::size_t(v[2])];
    // Each corner's weight: 1 at the corner, 0 on the opposite side, measured across that side's
    // height (the barycentric coordinates of the point projected into the triangle's plane).
    const auto weight = [&point](const glm::dvec3& corner, const glm::dvec3& from, const glm::dvec3& to) {
        const glm::dvec3 side = to - from;
        const glm::dvec3 height = corner - from - side * (glm::dot(corner - from, side) / glm::dot(side, side));
        return glm::dot(point - from, height) / glm::dot(height, height);
    };
    glm::dvec2 uv(0.0);
    const std::array<double, 3> weights{weight(a, b, c), weight(b, c, a), weight(c, a, b)};
    for (std::size_t corner = 0; corner < 3; ++corner) {
        const int index = triangle.uvs[corner];
        const glm::dvec2 at = index >= 0 && std::size_t(index) < mesh.uvs.size() ? mesh.uvs[std::size_t(index)]
                                                                                : kDefaultTriangleUv;
        uv += weights[corner] * at;
    }
    return uv;
}

glm::dvec2 sphereUv(const Sphere& sphere, const glm::dvec3& point) {
    glm::dvec3 d = point - sphere.center;
    const double length = glm::length(d);
    if (length == 0.0) return glm::dvec2(0.0);
    d /= length;
    const double v = 0.5 + std::asin(d.y) / std::numbers::pi;  // latitude, 0 at the south pole
    double u = 0.0;                                             // longitude from +x, towards +z
    const double across = d.x * d.x + d.z * d.z;
    if (across > kEpsilon) {
        if (d.z == 0.0) {
            u = d.x > 0.0 ? 0.0 : 0.5;
        } else {
            u = std::acos(d.x / std::sqrt(across)) / (2.0 * std::numbers::pi);
            if (d.z < 0.0) u = 1.0 - u;
        }
    }
    return {u, v};
}

glm::dvec2 boxUv(const Box& box, const glm::dvec3& point) {
    const glm::dvec3 size = box.maximum - box.minimum;
    const glm::dvec3 p = (point - box.minimum) / size;
    // The face the point lies on: the one it is nearest, relative to the box's size.
    std::size_t face = 0;
    double nearest = INFINITY;
    for (int axis = 0; axis < 3; ++axis) {
        const std::array<double, 2> off{std::fabs(p[axis]), std::fabs(1.0 - p[axis])};
        for (int side = 0; side < 2; ++side) {
            if (off[std::size_t(side)] < nearest) {
                nearest = off[std::size_t(side)];
                face = std::size_t(axis * 2 + side);
            }
        }
    }
    const FaceLayout& layout = kBoxFaces[face];
    return {layout.uOffset + layout.uScale * p[layout.uAxis], layout.vOffset + layout.vScale * p[layout.vAxis]};
}

glm::dvec2 torusUv(const Torus& torus, const glm::dvec3& point) {
    // u: round the y axis, clockwise seen from above, starting from -x; v: round the tube, from its
    // inner equator.
    constexpr double kTurn = 2.0 * std::numbers::pi;
    const double u = 1.0 - (std::atan2(point.z, point.x) + std::numbers::pi) / kTurn;
    const double across = std::hypot(point.x, point.z) - torus.majorRadius;
    const double v = (std::atan2(point.y, across) + std::numbers::pi) / kTurn;
    return {u, v};
}

// The patch's grid runs from uv_vectors' first corner to its second along the grid's v and on to its
// fourth and third along u (POV-Ray's Compute_Texture_UV, which takes the grid's (v, u)).
glm::dvec2 bicubicPatchUv(const BicubicPatch& patch, const glm::dvec2& parameters) {
    const auto& c = patch.uvCorners;
    const double along = parameters.y, across = parameters.x;
    const glm::dvec2 near = c[0] + along * (c[1] - c[0]);
    const glm::dvec2 far = c[3] + along * (c[2] - c[3]);
    return near + across * (far - near);
}

glm::dvec2 surfaceUv(const SceneObject& primitive, int element, const glm::dvec3& localPoint,
                     const glm::dvec3& worldPoint, const glm::dvec2& parameters) {
    if (const auto* mesh = std::get_if<Mesh>(&primitive.shape); mesh && element >= 0)
        return meshUv(*mesh->data, mesh->data->triangles[std::size_t(element)], localPoint);
    if (const auto* sphere = std::get_if<Sphere>(&primitive.shape)) return sphereUv(*sphere, localPoint);
    if (const auto* box = std::get_if<Box>(&primitive.shape)) return boxUv(*box, localPoint);
    if (const auto* torus = std::get_if<Torus>(&primitive.shape)) return torusUv(*torus, localPoint);
    if (const auto* patch = std::get_if<BicubicPatch>(&primitive.shape)) return bicubicPatchUv(*patch, parameters);
    return {worldPoint.x, worldPoint.y};
}

}  // namespace povtrace
