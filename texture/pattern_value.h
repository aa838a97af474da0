#pragma once
// A pattern's value at a point, as POV-Ray 3.7 computes it: the point is carried into the pattern's
// space through its warps (texture/warps.h), the pattern function gives a value, and frequency, phase
// and the wave type shape it. unevaluatedPart says what cannot be looked up yet.

#include "scene/pattern.h"
#include "texture/lookup_settings.h"
#include "texture/surface_point.h"
#include "texture/warps.h"  // patternPoint, which every caller needs first

#include <glm/vec3.hpp>

#include <string>

namespace povtrace {

// Empty if the pattern (with its warps) can be looked up; otherwise what of it cannot, for a message.
std::string unevaluatedPart(const Pattern& pattern);
inline bool canEvaluate(const Pattern& pattern) { return unevaluatedPart(pattern).empty(); }

// The pattern's value at a point already in its own space, shaped by frequency, phase and wave.
// `settings` give the scene's noise generator; without them it is POV-Ray 3.7's default. Without a
// surface, slope and aoi are 0, as POV-Ray's are where there is no intersection.
double patternValue(const Pattern& pattern, const glm::dvec3& point, const LookupSettings& settings = {},
                    const SurfacePoint* surface = nullptr);

// The name of the pattern's keyword ("checker", "image_map"...).
const char* patternName(PatternKind kind);

}  // namespace povtrace
