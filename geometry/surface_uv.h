#pragma once
// The (u, v) coordinates of a point on a primitive's surface, as POV-Ray 3.7's UVCoord gives them,
// for uv_mapping: a mesh interpolates its corners' uv_vectors, a sphere gives longitude and latitude,
// a box unfolds its six faces into a cross, a torus gives the angles round its two circles, a
// bicubic patch spreads its uv_vectors over its grid. Shapes without coordinates of their own give
// the point's x and y in world space, as POV-Ray's do.

#include "scene/scene.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace povtrace {

// `localPoint` is the hit in the primitive's own space, `worldPoint` the same hit in world space;
// `element` is the triangle of a mesh that was hit; `parameters` a bicubic patch's own (u, v) there.
glm::dvec2 surfaceUv(const SceneObject& primitive, int element, const glm::dvec3& localPoint,
                     const glm::dvec3& worldPoint, const glm::dvec2& parameters = glm::dvec2(0.0));

// The parts, for the tests.
glm::dvec2 meshUv(const MeshData& mesh, const MeshTriangle& triangle, const glm::dvec3& point);
glm::dvec2 sphereUv(const Sphere& sphere, const glm::dvec3& point);
glm::dvec2 boxUv(const Box& box, const glm::dvec3& point);
glm::dvec2 torusUv(const Torus& torus, const glm::dvec3& point);
glm::dvec2 bicubicPatchUv(const BicubicPatch& patch, const glm::dvec2& parameters);

}  // namespace povtrace
