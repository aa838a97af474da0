#pragma once
// POV-Ray's solid noise, value for value: the lattice noise of its noise generators 1 (original)
// and 2 (range corrected, 3.7's default), Perlin's gradient noise (generator 3), the vector noise
// DNoise, and the fractal sums built on them (turbulence). Patterns (bozo, granite, turbulence and
// warps), f_noise3d and the other noise functions of functions.inc, and vturbulence() use these.
// They must be POV-Ray's exact arithmetic on its exact tables (scene/hash_table.h and a table of
// 267 random gradients), or every noisy texture lands elsewhere.

#include <glm/vec3.hpp>

namespace povtrace {

// noise_generator 1 or 2 (the lattice noise) or 3 (Perlin's); other values behave as 1.
// The value lies in [0, 1].
double noise(const glm::dvec3& p, int generator);

// Vector-valued lattice noise, each component about -1 to 1 (the same for every generator).
glm::dvec3 dnoise(const glm::dvec3& p);

// POV-Ray's turbulence parameters: octaves, lambda (frequency step) and omega (amplitude step).
struct TurbulenceParameters {
    int octaves = 6;
    double lambda = 2.0;
    double omega = 0.5;
};

// The fractal sum of noise(): POV-Ray's Turbulence().
double turbulence(const glm::dvec3& p, const TurbulenceParameters& parameters, int generator);

// The fractal sum of dnoise(): POV-Ray's DTurbulence(), what `turbulence` warps and vturbulence() use.
glm::dvec3 dturbulence(const glm::dvec3& p, const TurbulenceParameters& parameters);

}  // namespace povtrace
