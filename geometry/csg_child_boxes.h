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
#include <utility>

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
    for (int axis = 0; axis < 3; ++axis) {
        const double o = ray.origin[axis], d = ray.direction[axis];
        if (d == 0) {
            if (o < box.minimum[axis] || o > box.maximum[axis]) return INFINITY;
            continue;
        }
        double t1 = (box.minimum[axis] - o) / d, t2 = (box.maximum[axis] - o) / d;
        if (t1 > t2) std::swap(t1, t2);
        if (t1 > from) from = t1;
        if (t2 < to) to = t2;
    }
    return from <= to ? from : INFINITY;
}

}  // namespace povtrace
