#pragma once
// A pigment's colour at a point in world space, as POV-Ray 3.7's Compute_Pigment gives it: the
// pattern's value picks two neighbouring entries of its map and blends them.

#include "scene/color.h"
#include "scene/pigment.h"
#include "texture/lookup_settings.h"
#include "texture/surface_point.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace povtrace {

// Empty if the pigment, its maps and everything in them can be looked up; otherwise what cannot.
std::string unevaluatedPart(const Pigment& pigment);

// The colour where the pigment has one; nullopt outside a `once` image_map, where POV-Ray's
// Compute_Pigment finds none (pigment_pattern then counts it as 0).
std::optional<Color> findPigmentColor(const Pigment& pigment, const glm::dvec3& point, const LookupSettings& settings,
                                      const SurfacePoint* surface = nullptr);

// Black for what cannot be looked up yet; clear outside a `once` image_map.
// `surface`, where there is one, is what slope and aoi read.
Color pigmentColor(const Pigment& pigment, const glm::dvec3& point, const LookupSettings& settings,
                   const SurfacePoint* surface = nullptr);
// pigmentColor for a caller that has asked unevaluatedPart once already: `evaluable` is its answer
// (empty), so that a pigment looked up again and again is not checked again each time.
Color pigmentColor(const Pigment& pigment, bool evaluable, const glm::dvec3& point, const LookupSettings& settings,
                   const SurfacePoint* surface = nullptr);

}  // namespace povtrace
