#pragma once
// The bicubic Bezier patch as POV-Ray 3.7 draws it: the control net is halved (de Casteljau) until a
// piece is flat to within `flatness` or the u_steps / v_steps levels are used up, and each final piece
// is two flat triangles between its corners, shaded with the patch's own normals at those corners
// interpolated across the triangle. A patch has no inside.

#include "geometry/ray.h"
#include "geometry/shape_hits.h"
#include "scene/shape.h"

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace povtrace {

// The 4 x 4 control net; net[i][j] weighs the i-th Bernstein polynomial in u and the j-th in v.
using BezierNet = std::array<std::array<glm::dvec3, 4>, 4>;

BezierNet bezierNetOf(const BicubicPatch& patch);

// The surface point at (u, v) and its unit normal dP/du x dP/dv, <1, 0, 0> where that vanishes.
void bezierSurfacePoint(const BezierNet& net, double u, double v, glm::dvec3& point, glm::dvec3& normal);

// How far the net strays from the plane of three of its corners; negative when the corners are too
// close together to make a plane (such a piece is never flat).
double bezierNetFlatness(const BezierNet& net);

// The two halves of the net in u (the first index) and in v (the second).
void splitBezierNetInU(const BezierNet& net, BezierNet& low, BezierNet& high);
void splitBezierNetInV(const BezierNet& net, BezierNet& low, BezierNet& high);

void bicubicPatchHits(const BicubicPatch& patch, const Ray& ray, double minDistance, double maxDistance,
                      std::vector<LocalHit>& hits);

}  // namespace povtrace
