#pragma once
// POV-Ray's lathe: an outline of <radius, height> spline pieces (spline_segment.h) turned about
// the y axis. A ray meets a piece where the outline's radius at the ray's height equals the ray's
// distance from the axis: a polynomial in the piece's parameter of twice the spline's degree.

#include "geometry/ray.h"
#include "geometry/revolution_shell.h"
#include "geometry/shape_hits.h"
#include "scene/shape.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

// Every crossing with distance in (minDistance, maxDistance), beyond POV-Ray's depth tolerance.
void latheHits(const Lathe& lathe, const Ray& ray, double minDistance, double maxDistance, std::vector<LocalHit>& hits);

// Whether the point lies inside: a ray from it straight out from the axis crosses the outline an
// odd number of times.
bool latheInside(const Lathe& lathe, const glm::dvec3& point);

// The cylinder POV-Ray bounds a lathe by: the largest radius its pieces reach, their lowest and
// highest points.
RevolutionExtent latheExtent(const Lathe& lathe);

}  // namespace povtrace
