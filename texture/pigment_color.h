#pragma once
// A pigment's colour at a point in world space, as POV-Ray 3.7's Compute_Pigment gives it: the
// pattern's value picks two neighbouring entries of its map and blends them.

#include "scene/color.h"
#include "scene/pigment.h"
#include "texture/lookup_settings.h"

#include <glm/vec3.hpp>

#include <string>

namespace povtrace {

// Empty if the pigment, its maps and everything in them can be looked up; otherwise what cannot.
std::string unevaluatedPart(const Pigment& pigment);

// Black for what cannot be looked up yet.
Color pigmentColor(const Pigment& pigment, const glm::dvec3& point, const LookupSettings& settings);

}  // namespace povtrace
