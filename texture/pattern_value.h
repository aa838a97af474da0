#pragma once
// A pattern's value at a point, as POV-Ray 3.7 computes it: the point is carried into the pattern's
// space through its warps, the pattern function gives a value, and frequency, phase and the wave type
// shape it. Only some patterns and warps can be looked up yet; canEvaluate says which.

#include "scene/pattern.h"

#include <glm/vec3.hpp>

#include <string>

namespace povtrace {

// Empty if the pattern (with its warps) can be looked up; otherwise what of it cannot, for a message.
std::string unevaluatedPart(const Pattern& pattern);
inline bool canEvaluate(const Pattern& pattern) { return unevaluatedPart(pattern).empty(); }

// The point in the pattern's own space: every warp undone, newest first.
glm::dvec3 patternPoint(const Pattern& pattern, const glm::dvec3& point);

// The pattern's value at a point already in its own space, shaped by frequency, phase and wave.
double patternValue(const Pattern& pattern, const glm::dvec3& point);

// The name of the pattern's keyword ("checker", "image_map"...).
const char* patternName(PatternKind kind);

}  // namespace povtrace
