#pragma once
// The camera as POV-Ray 3.7 leaves it after parsing: a location and three spanning vectors.
// A primary ray leaves `location` along direction + x*right + y*up for x, y in [-0.5, 0.5].

#include <glm/vec3.hpp>

namespace povtrace {

enum class Projection { Perspective, Orthographic };

struct Camera {
    Projection projection = Projection::Perspective;
    glm::dvec3 location{0, 0, 0};
    glm::dvec3 direction{0, 0, 1};
    glm::dvec3 up{0, 1, 0};
    glm::dvec3 right{1.33, 0, 0};  // POV-Ray's default, not 4/3
    glm::dvec3 sky{0, 1, 0};
};

}  // namespace povtrace
