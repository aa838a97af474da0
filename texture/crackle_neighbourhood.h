#pragma once
// The random points that crackle measures its distances to: one per unit cube, for the 81 cubes
// whose point may be nearest to a point in a given cube. A lookup needs all 81, and consecutive
// lookups (a height_field sampling a crackle function, the pixels of one surface) mostly fall in the
// cube the previous one did, so each thread keeps the last cube's points, as POV-Ray keeps its
// cache of them. The points are the same doubles either way.

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>

namespace povtrace {

constexpr std::size_t kCrackleNeighbours = 81;

// The offsets of the 81 cubes from the centre one: -2 to 2 on each axis, with at most one of them 2
// away. In POV-Ray's order, which decides ties.
const std::array<glm::ivec3, kCrackleNeighbours>& crackleNeighbourOffsets();

// The random point of unit cube `cell`: the cube's corner plus three entries of the pattern table.
glm::dvec3 cellPoint(const glm::ivec3& cell);

// cellPoint of each of the cubes around `cube`, in the order of crackleNeighbourOffsets. Valid until
// the same thread asks for another cube.
const std::array<glm::dvec3, kCrackleNeighbours>& crackleNeighbourhood(const glm::ivec3& cube);

}  // namespace povtrace
