#pragma once
// A box around each CSG child, in the CSG's own space, so that a ray that cannot meet a child skips
// working out its hits: its list of hits is then empty, as the shape's own test would have found.
//
// The boxes are bounds.h's (POV-Ray's rules, single precision) grown by a margin that covers both
// their rounding and the rounding of the hits, so that no hit the shape test finds lies outside.
// Only children whose every hit the box is known to hold get one: shapes with closed-form hits and
// CSG of them; unbounded and inverse children, and the others, are always tested.

#include "geometry/ray.h"
#include "scene/scene.h"

#include <cmath>

namespace povtrace {

// Fills childBoxes of every CSG in the object: its own, its children's, its clipping and bounding
// objects'. Call once the object has its final transformations (they move the boxes).
void boxCsgChildren(SceneObject& object);

// The box of one child as boxCsgChildren works it out; parent space is the CSG's own.
CsgChildBox csgChildBox(const SceneObject& child);

// The least distance in (lo, hi) from which the ray may meet what the box holds, lo for an unbounded
// box, and infinity where the ray surely never does. No hit lies nearer than it.
inline double boxEntry(const CsgChildBox& box, const Ray& ray, double lo, double hi) {
    if (!box.bounded) return lo;
    double from = lo, to = hi;
    return clipToSlabs(box.minimum, box.maximum, ray, from, to) ? from : INFINITY;
}

}  // namespace povtrace
