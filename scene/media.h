#pragma once
// A participating medium: what fills an object's inside (or the whole scene) and absorbs, emits or
// scatters light. Defaults are POV-Ray 3.7's for scenes of version 3.5 and later.

#include "scene/color.h"
#include "scene/pigment.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

// scattering { TYPE, COLOR [eccentricity F] [extinction F] }
struct Scattering {
    int type = 1;  // 1 isotropic, 2 Mie haze, 3 Mie murky, 4 Rayleigh, 5 Henyey-Greenstein
    glm::dvec3 color{0.0};
    double eccentricity = 0.0;
    double extinction = 1.0;
};

struct Media {
    int method = 3;
    int intervals = 1;
    int minimumSamples = 10;
    int maximumSamples = 10;
    double confidence = 0.9;
    double variance = 1.0 / 128.0;
    double ratio = 0.9;
    double jitter = 0.0;
    int aaLevel = 3;
    double aaThreshold = 0.1;
    bool collect = true;  // collect: photons gathered into the medium
    glm::dvec3 absorption{0.0};
    glm::dvec3 emission{0.0};
    Scattering scattering;
    bool hasScattering = false;
    // density { } blocks, multiplied together; none: density 1 everywhere.
    std::vector<Pigment> densities;
};

}  // namespace povtrace
