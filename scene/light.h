#pragma once

#include "scene/color.h"

#include <glm/vec3.hpp>

namespace povtrace {

struct LightSource {
    glm::dvec3 position{0.0};
    Color color;
};

}  // namespace povtrace
