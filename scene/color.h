#pragma once
// POV-Ray colours carry, beside red, green and blue, a filter and a transmit amount.

#include <glm/vec3.hpp>

namespace povtrace {

struct Color {
    glm::dvec3 rgb{0.0};
    double filter = 0.0;
    double transmit = 0.0;
};

}  // namespace povtrace
