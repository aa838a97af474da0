#pragma once
// Rays against placed objects: every primitive, CSG (union, merge, intersection, difference),
// inverse and clipped_by, each object moved by its transformation.

#include "geometry/ray.h"
#include "scene/scene.h"

#include <optional>
#include <vector>

namespace povtrace {

struct SurfaceHit {
    double distance = 0.0;
    // Out of the solid (into it for an inverted one), unit length, in the space the ray was given in.
    glm::dvec3 normal{0.0};
    const SceneObject* object = nullptr;  // the primitive hit (inside CSG: the child)
    int element = -1;                     // the triangle of a mesh that was hit
    // Where the ray met the primitive, in the primitive's own space: what its uv coordinates are
    // worked out from (geometry/surface_uv.h), whatever CSG and transformations lie above it.
    glm::dvec3 localPoint{0.0};
    glm::dvec2 parameters{0.0};  // a bicubic patch's own (u, v) at the hit (LocalHit::parameters)
};

// Every hit with distance in (minDistance, maxDistance), in no particular order. The ray is in the
// space that the object's transformation maps into (world space for the scene's objects); distances
// are in units of its direction.
void allHits(const SceneObject& object, const Ray& ray, double minDistance, double maxDistance,
             std::vector<SurfaceHit>& hits);

// The nearest of them.
std::optional<SurfaceHit> nearestHit(const SceneObject& object, const Ray& ray, double minDistance, double maxDistance);

// Whether `point` (in the same space as a ray would be) is inside the object, as POV-Ray's inside().
bool inside(const SceneObject& object, const glm::dvec3& point);

// Whether the object's inside changes only where a ray crosses one of the surfaces allHits finds: a
// closed solid, or CSG of them, neither clipped nor bounded. (An open cylinder, a disc or a clip
// lets a ray pass from outside to inside with no hit.)
bool insideChangesOnlyAtHits(const SceneObject& object);

// Whether every primitive in the object (CSG children, clipping objects) has a surface the geometry
// module intersects.
bool fullyIntersectable(const SceneObject& object);

// The same for what the renderer draws.
bool renderable(const Shape& shape);
bool renderable(const SceneObject& object);

}  // namespace povtrace
