#pragma once
// height_field: a grid of heights over the unit square, each cell split into two triangles along the
// diagonal from (x+1, z) to (x, z+1), as POV-Ray 3.7 builds it.

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "geometry/shape_hits.h"
#include "scene/height_field.h"

#include <vector>

namespace povtrace {

// Every crossing with distance in (minDistance, maxDistance), walking the cells the ray passes over.
void heightFieldHits(const HeightField& field, const Ray& ray, double minDistance, double maxDistance,
                     std::vector<LocalHit>& hits);

// The nearest crossing: the walk stops at the first cell that has one.
bool heightFieldNearestHit(const HeightField& field, const Ray& ray, double minDistance, double maxDistance,
                           LocalHit& nearest);

// Below the surface (and above the water level's cut), within the unit square.
bool heightFieldInside(const HeightField& field, const glm::dvec3& point);

// POV-Ray's box: the unit square, from the lower of the lowest height and the water level to the
// highest height, each widened by a thousandth of a 16-bit step.
BoundingBox heightFieldBox(const HeightField& field);

}  // namespace povtrace
