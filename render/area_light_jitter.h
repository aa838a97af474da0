#pragma once
// Where a jittered area light's sample lies within its cell. POV-Ray 3.7 moves each of the u and v
// indices of a sample by a uniform offset in [-0.5, 0.5) drawn from a per-thread stream of random
// numbers, so that its pictures change from run to run and with the thread count. Here the offsets
// come from a hash of the lit point, the light and the cell instead: as evenly spread as POV-Ray's,
// but the same in every run and for any thread count (a pixel's rays always meet the same points).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>

namespace povtrace {

// The offset of cell (u, v) of light number `light`, seen from `point`: x for u, y for v.
glm::dvec2 areaLightJitter(const glm::dvec3& point, std::size_t light, int u, int v);

}  // namespace povtrace
