#pragma once
// How a normal { } block bends a surface's normal, as POV-Ray 3.7's Perturb_Normal does: bumps,
// dents and wrinkles push it along vector noise, ripples, waves and quilted by formulas of their own
// (texture/pattern_bumps.h); any other pattern tilts it by the pattern's slope,
// sampled at four points of a small tetrahedron around the hit (`accuracy` apart); a normal_map
// blends the normals of its entries. The normal is carried into the pattern's space and back.

#include "scene/normal.h"
#include "texture/lookup_settings.h"
#include "texture/surface_point.h"

#include <glm/vec3.hpp>

#include <string>

namespace povtrace {

// Empty if the renderer can bend normals this way; otherwise what it cannot, for a message.
std::string unevaluatedPart(const Normal& normal);

// A normal carried into a pattern's space (POV-Ray's Warp_Normal) and back out (UnWarp_Normal):
// through the transformations among its warps, normalised unless the pattern has no_bump_scale.
glm::dvec3 intoPatternSpace(const Pattern& pattern, glm::dvec3 n);
glm::dvec3 outOfPatternSpace(const Pattern& pattern, glm::dvec3 n);

// The bent normal at `point` (world space) of a surface whose unbent normal is `normal` (unit).
// `surface`, where there is one, gives uv_mapping its (u, v); without it a uv_mapping normal leaves
// the normal as it is.
glm::dvec3 perturbedNormal(const Normal& normal, const glm::dvec3& point, const glm::dvec3& surfaceNormal,
                           const LookupSettings& settings, const SurfacePoint* surface = nullptr);

}  // namespace povtrace
