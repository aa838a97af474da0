#pragma once
// interior { caustics F }: POV-Ray's faked caustics. A shadow ray that passes a clear surface carries
// more light where it crosses the surface head-on than where it grazes it, so the bumps of a water
// surface throw bright patches without photons.

#include <glm/vec3.hpp>

namespace povtrace {

// POV-Ray keeps the value written times this: the exponent below is that large so that only
// near-perpendicular crossings brighten.
inline constexpr double kFakeCausticsScale = 45.0;

// The factor one texture layer multiplies the light it lets through by: 1 + |N.D|^(45 caustics), so
// between 1 (grazing) and 2 (head-on). `normal` is the layer's (bent) normal and `direction` the
// shadow ray's, both unit; caustics 0 leaves the light as it is.
double fakeCausticsGain(double caustics, const glm::dvec3& normal, const glm::dvec3& direction);

}  // namespace povtrace
