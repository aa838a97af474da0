#pragma once
// Carrying a point into a pattern's own space, as POV-Ray 3.7's Warp_EPoint does: every warp and
// transformation undone, newest first, then the classic turbulence (which marble and wood leave to
// the pattern itself), and the result kept within +-1e17.

#include "scene/pattern.h"

#include <glm/vec3.hpp>

namespace povtrace {

glm::dvec3 patternPoint(const Pattern& pattern, const glm::dvec3& point);

}  // namespace povtrace
