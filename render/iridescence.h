#pragma once
// finish { irid }: POV-Ray 3.7's thin-film interference. A film of constant index but varying
// thickness tints each light's diffuse and highlight contribution, and the mirrored colour, by a
// factor per channel that swings around 1 with the phase the film gives each wavelength.

#include "scene/finish.h"

#include <glm/vec3.hpp>

namespace povtrace {

// The film's thickness at `point`: as given, or varied by about +-turbulence of itself with a
// fixed turbulence (5 octaves, lambda 2, omega 0.5) of the scene's noise generator.
double iridFilmThickness(const Iridescence& irid, const glm::dvec3& point, int noiseGenerator);

// The factor for light arriving along `toLight` and seen along `eye` (either sign: only the
// cosines' sizes count) on a surface with unit `normal`: 1 + amount * cos(2 pi thickness
// (|cos light| + |cos eye|) / wavelength), per channel.
glm::dvec3 iridFactor(const Iridescence& irid, double filmThickness, const glm::dvec3& wavelengths,
                      const glm::dvec3& toLight, const glm::dvec3& eye, const glm::dvec3& normal);

}  // namespace povtrace
