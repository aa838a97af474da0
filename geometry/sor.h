#pragma once
// POV-Ray's surface of revolution: the squared radius a cubic polynomial of the height on each
// piece between two of the points (the first and last points only guide the slopes at the ends),
// turned about the y axis, with flat caps unless open. Along a ray the surface is a cubic in the
// distance.

#include "geometry/ray.h"
#include "geometry/revolution_shell.h"
#include "geometry/shape_hits.h"
#include "scene/shape.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

// Every crossing with distance in (minDistance, maxDistance), beyond POV-Ray's depth tolerance.
void sorHits(const Sor& sor, const Ray& ray, double minDistance, double maxDistance, std::vector<LocalHit>& hits);

// Whether the point lies inside the surface (caps or not).
bool sorInside(const Sor& sor, const glm::dvec3& point);

// The cylinder POV-Ray bounds the surface by.
RevolutionExtent sorExtent(const Sor& sor);

}  // namespace povtrace
