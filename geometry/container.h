#pragma once
// The box or sphere that contains an isosurface (contained_by): where a ray runs inside it, the
// faces it crosses there, and whether a point is inside, with POV-Ray's conventions.

#include "geometry/ray.h"
#include "scene/implicit.h"

#include <glm/vec3.hpp>

namespace povtrace {

// The stretch of a ray inside a container, from `entry` to `exit` (ray parameters), with the
// outward normals of the faces crossed there. A box's entry is never before the ray's origin (0,
// with no face, when the origin is inside); a sphere's may be.
struct ContainerSpan {
    double entry = 0.0, exit = 0.0;
    glm::dvec3 entryNormal{0.0}, exitNormal{0.0};
};

// False when the ray misses the container or has left it already. A box's corner1 must be its low
// corner (the parser orders them).
bool containerSpan(const Container& container, const Ray& ray, ContainerSpan& span);

// Faces count as inside.
bool containerInside(const Container& container, const glm::dvec3& point);

}  // namespace povtrace
