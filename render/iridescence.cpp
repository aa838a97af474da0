#include "render/iridescence.h"

#include "scene/noise.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {

double iridFilmThickness(const Iridescence& irid, const glm::dvec3& point, int noiseGenerator) {
    if (irid.turbulence == 0.0) return irid.thickness;
    constexpr TurbulenceParameters kFilmTurbulence{5, 2.0, 0.5};
    // Mostly within [0, 1] (its octaves can add up to nearly 2): shifted to centre on 0, it thins
    // or thickens the film.
    const double variation = 2.0 * turbulence(point, kFilmTurbulence, noiseGenerator) - 1.0;
    return irid.thickness * (1.0 + variation * irid.turbulence);
}

glm::dvec3 iridFactor(const Iridescence& irid, double filmThickness, const glm::dvec3& wavelengths,
                      const glm::dvec3& toLight, const glm::dvec3& eye, const glm::dvec3& normal) {
    const double path = std::fabs(glm::dot(normal, toLight)) + std::fabs(glm::dot(normal, eye));
    const double phase = 2.0 * M_PI * filmThickness * path;
    glm::dvec3 factor;
    for (int c = 0; c < 3; ++c) factor[c] = 1.0 + irid.amount * std::cos(phase / wavelengths[c]);
    return factor;
}

}  // namespace povtrace
