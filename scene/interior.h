#pragma once
// What an object is inside: how it bends and tints light passing through, and the media filling it.

#include "scene/color.h"
#include "scene/media.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

struct Interior {
    double ior = 1.0;
    double caustics = 0.0;  // as written (POV-Ray scales it by 45 internally)
    double dispersion = 1.0;
    int dispersionSamples = 7;
    double fadeDistance = 0.0;
    double fadePower = 0.0;
    glm::dvec3 fadeColor{0.0};
    std::vector<Media> media;
};

}  // namespace povtrace
