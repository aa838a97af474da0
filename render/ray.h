#pragma once

#include <glm/vec3.hpp>

namespace povtrace {

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0, 0, 1};  // unit length

    glm::dvec3 at(double t) const { return origin + t * direction; }
};

}  // namespace povtrace
