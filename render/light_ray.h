#pragma once
// The ray from a surface point towards a light, and how much of the light's colour arrives along it
// (spotlight and cylinder cones, fade_distance), as POV-Ray 3.7 computes them.

#include "scene/light.h"

#include <glm/vec3.hpp>

namespace povtrace {

struct LightRay {
    glm::dvec3 direction{0.0};  // unit, towards the light
    double distance = 0.0;      // to the light along it (to its plane for parallel and cylinder lights)
};

// `offset` moves the light's centre, for one sample of an area light.
LightRay lightRay(const LightSource& light, const glm::dvec3& point, const glm::dvec3& offset = glm::dvec3(0.0));

// The fraction of the light's colour that reaches the point: 1 for a plain point light near enough.
double lightAttenuation(const LightSource& light, const glm::dvec3& point, const LightRay& ray);

}  // namespace povtrace
