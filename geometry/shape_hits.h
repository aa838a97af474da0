#pragma once
// Each primitive in its own space: every crossing of a ray with its surface, and whether a point is
// inside it. CSG, transformations and clipping are intersect.h's business.

#include "geometry/ray.h"
#include "scene/shape.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <memory>
#include <vector>

namespace povtrace {

struct LocalHit {
    double distance = 0.0;   // along the ray, in units of its direction
    glm::dvec3 normal{0.0};  // outward, in the shape's space, not necessarily unit length
    int element = -1;        // which triangle of a mesh; -1 for other shapes
    glm::dvec2 parameters{0.0};  // a bicubic patch's (u, v) on its own grid there, for its uv coordinates
};

// The kd-tree over a mesh's triangles, for MeshData::triangleTree (null for a few triangles).
std::shared_ptr<const KdTree> buildTriangleTree(const MeshData& mesh);

// POV-Ray takes a smooth triangle as degenerate, and never hits it, unless its three corner normals
// all lie strictly on one side of its face.
bool cornerNormalsAgree(const SmoothTriangle& triangle);

// Whether the shape has a surface of its own to hit: every primitive except an isosurface or
// parametric whose function cannot be evaluated yet; not CSG, which intersect.h handles.
bool hasSurface(const Shape& shape);

// Every hit with distance in (minDistance, maxDistance), in no particular order. Not for Csg.
void shapeHits(const Shape& shape, const Ray& ray, double minDistance, double maxDistance, std::vector<LocalHit>& hits);

// The nearest of those hits, as the first of the nearest in shapeHits' list. Not for Csg.
bool shapeNearestHit(const Shape& shape, const Ray& ray, double minDistance, double maxDistance, LocalHit& nearest);

// Whether `point` is inside the primitive. Surfaces without an inside (triangles, discs, polygons,
// meshes without inside_vector) have none, as in POV-Ray. Not for Csg.
bool shapeInside(const Shape& shape, const glm::dvec3& point);

}  // namespace povtrace
