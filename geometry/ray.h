#pragma once

#include <glm/vec3.hpp>

namespace povtrace {

// A ray: the points origin + t * direction. The renderer's rays have unit directions; trace() passes
// the scene's direction as written, and distances are then in units of it.
struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0, 0, 1};

    glm::dvec3 at(double t) const { return origin + t * direction; }
};

}  // namespace povtrace
