#pragma once
// The superellipsoid (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1 in its box -1..1, as POV-Ray 3.7
// finds it: the ray is sampled where the function's pieces change and each bracketed root refined.

#include "geometry/ray.h"
#include "geometry/shape_hits.h"
#include "scene/shape.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

// The superellipsoid's function, 0 on the surface and negative inside.
double superellipsoidValue(const Superellipsoid& shape, const glm::dvec3& p);

// Its outward normal at a point of the surface (not unit length).
glm::dvec3 superellipsoidNormal(const Superellipsoid& shape, const glm::dvec3& p);

void superellipsoidHits(const Superellipsoid& shape, const Ray& ray, double minDistance, double maxDistance,
                        std::vector<LocalHit>& hits);

bool superellipsoidInside(const Superellipsoid& shape, const glm::dvec3& p);

}  // namespace povtrace
