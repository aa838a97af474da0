#pragma once
// POV-Ray's prism: an outline of spline pieces in the x-z plane (spline_segment.h) swept along y
// from height1 to height2, straight up (linear_sweep) or scaled with the height from the origin
// (conic_sweep), closed by flat caps unless open. A ray meets a piece where a polynomial in the
// piece's parameter vanishes; a point is inside the outline when a ray from it along +x crosses
// the outline an odd number of times.

#include "geometry/ray.h"
#include "geometry/shape_hits.h"
#include "scene/shape.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

// Every crossing with distance in (minDistance, maxDistance), beyond POV-Ray's depth tolerance.
void prismHits(const Prism& prism, const Ray& ray, double minDistance, double maxDistance, std::vector<LocalHit>& hits);

bool prismInside(const Prism& prism, const glm::dvec3& point);

// Whether <u, v> lies inside the outline (before any conic scaling).
bool insideOutline(const Prism& prism, double u, double v);

// The box POV-Ray bounds the prism by: the outline's rectangle in x and z (scaled by both heights
// for a conic sweep), from the lower height to the higher.
struct PrismExtent {
    glm::dvec3 low, high;
};
PrismExtent prismExtent(const Prism& prism);

}  // namespace povtrace
