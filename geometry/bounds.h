#pragma once
// Axis-aligned bounding boxes of placed objects, as POV-Ray computes them: the scene sees them through
// min_extent() and max_extent(), so they follow POV-Ray's own rules rather than being the tightest box.
//   - each primitive has a box in a canonical space of its own (a cylinder's: the unit cylinder along
//     z), carried to world space through its transformation: the box around the 8 moved corners;
//   - a sphere moved only by rotations, uniform scales and translations keeps a tight box;
//   - unbounded shapes (plane, poly, ...) have POV-Ray's "infinite" box, +-1e10;
//   - union and merge take the box around their children's, intersection the overlap of its
//     children's (a plane along an axis cuts it), difference the first child's;
//   - clipped_by, bounded_by and inverse leave the box as the shape's, except for a poly: it takes
//     its first clipped_by object's box, narrowed to its bounded_by and other clipped_by boxes.
// POV-Ray stores a box as a single-precision corner and size; bounds() rounds the same way.

#include "scene/scene.h"

#include <glm/vec3.hpp>

namespace povtrace {

struct BoundingBox {
    glm::dvec3 minimum{0.0};
    glm::dvec3 maximum{0.0};
};

// POV-Ray's box for what it cannot bound.
constexpr double kUnboundedExtent = 1e10;

// Whether the box reaches POV-Ray's "infinite" extent along some axis.
inline bool isUnbounded(const BoundingBox& box) {
    for (int axis = 0; axis < 3; ++axis)
        if (box.maximum[axis] >= kUnboundedExtent || box.minimum[axis] <= -kUnboundedExtent) return true;
    return false;
}

// POV-Ray's Compute_Coordinate_Transform: the unit shape along z scaled to (radius, radius, length),
// turned about (-up.y, up.x, 0) until z points along `up` (a unit vector), and moved to `origin`.
Transform coordinateFrame(const glm::dvec3& origin, glm::dvec3 up, double radius, double length);

// The object's box in the space its transformation maps into.
BoundingBox bounds(const SceneObject& object);

}  // namespace povtrace
