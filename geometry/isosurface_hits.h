#pragma once
// The isosurface: where a function of x, y, z equals the threshold, inside its container. The
// crossings are found as POV-Ray finds them, by halving the stretch of the ray inside the container
// for as long as max_gradient allows a crossing in it, down to `accuracy`, so that the same holes and
// the same artefacts appear where max_gradient is too low.

#include "geometry/shape_hits.h"

#include <vector>

namespace povtrace {

// Whether the function can be evaluated (not one built on a pattern that cannot be looked up yet).
bool isosurfaceDrawable(const Isosurface& iso);

// Every crossing in (minDistance, maxDistance), up to max_trace of them, and where the surface is
// closed, the container's faces where they cut the inside.
void isosurfaceHits(const Isosurface& iso, const Ray& ray, double minDistance, double maxDistance,
                    std::vector<LocalHit>& hits);

// Inside the container and where the function is at most the threshold.
bool isosurfaceInside(const Isosurface& iso, const glm::dvec3& point);

}  // namespace povtrace
