#pragma once
// The patterns whose normal POV-Ray 3.7 bends by a formula of their own instead of by the pattern's
// slope: ripples and waves push it away from each wave source by the wave's sine there, quilted
// along each cube's offset from its centre, shortened by the quilting curve. Each gives what it adds
// to the normal, at a point in the pattern's space, `amount` being the normal's bump size.

#include "scene/pattern.h"
#include "texture/wave_sources.h"

#include <glm/vec3.hpp>

namespace povtrace {

glm::dvec3 ripplesBump(const Pattern& pattern, double amount, const glm::dvec3& p, const WaveSources& sources);
glm::dvec3 wavesBump(const Pattern& pattern, double amount, const glm::dvec3& p, const WaveSources& sources);
glm::dvec3 quiltedBump(const Pattern& pattern, double amount, const glm::dvec3& p);

}  // namespace povtrace
