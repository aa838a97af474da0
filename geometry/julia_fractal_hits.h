#pragma once
// julia_fractal: the 3-d slice of a quaternion or hypercomplex Julia set, marched as POV-Ray 3.7 does
// it — steps of a distance estimate (at least 1/precision) inside a bounding sphere, then bisection.

#include "geometry/ray.h"
#include "geometry/shape_hits.h"
#include "scene/implicit.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

// The radius of the sphere outside which every orbit escapes; POV-Ray bounds the shape by it.
double juliaBoundingRadius(const JuliaFractal& julia);

void juliaFractalHits(const JuliaFractal& julia, const Ray& ray, double minDistance, double maxDistance,
                      std::vector<LocalHit>& hits);

// Whether the orbit of the point stays bounded for max_iteration steps.
bool juliaFractalInside(const JuliaFractal& julia, const glm::dvec3& p);

}  // namespace povtrace
