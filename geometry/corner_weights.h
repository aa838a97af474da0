#pragma once
// How much each corner of a triangle counts at a point on it: the weights POV-Ray gives a mesh
// face's three textures (Mesh::Determine_Textures), each one less the point's fraction of the way
// from that corner to the opposite side, normalised to sum to one.

#include <glm/vec3.hpp>

#include <array>

namespace povtrace {

// The fraction t of the way from `a` to the opposite side `bc` at which `point` lies on the line
// from `a` through it (POV-Ray's Calculate_Smooth_T); 0 where the triangle is too thin to tell.
double fractionTowardsOppositeSide(const glm::dvec3& point, const glm::dvec3& a, const glm::dvec3& b,
                                   const glm::dvec3& c);

// In single precision, as POV-Ray keeps colour weights.
std::array<float, 3> cornerWeights(const glm::dvec3& point, const glm::dvec3& p1, const glm::dvec3& p2,
                                   const glm::dvec3& p3);

}  // namespace povtrace
