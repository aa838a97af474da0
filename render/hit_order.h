#pragma once
// Which of two surfaces at exactly the same distance a ray sees, as POV-Ray decides it. POV-Ray
// puts every object (a union's children each on their own, see Parser::placeInScene) in a
// hierarchy of bounding boxes and takes them from a queue ordered by where the ray enters each box;
// of equal hits the one taken first stays. That entry distance is reckoned in single precision, so
// where two coinciding surfaces tie (a box lying flush in a board), rounding picks one pixel by
// pixel: the speckle of coincident surfaces in POV-Ray's pictures. Here a tie goes to the object
// whose own box the ray enters first by the same arithmetic (the hierarchy's inner boxes are not
// modelled), and between equal entries to the object earlier in the scene.

#include "geometry/bounds.h"
#include "geometry/ray.h"

namespace povtrace {

// Where POV-Ray's bounding-box queue places the box for this ray (its Check_And_Enqueue): the
// distance at which the ray enters the box, in single precision; infinity where that arithmetic
// misses the box, minus infinity for an unbounded box, which POV-Ray always takes first.
double queueDistance(const BoundingBox& box, const Ray& ray);

}  // namespace povtrace
