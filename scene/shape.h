#pragma once
// The geometric primitives, as plain data. The renderer knows how to intersect each one.

#include <glm/vec3.hpp>

#include <variant>

namespace povtrace {

struct Sphere {
    glm::dvec3 center{0.0};
    double radius = 1.0;
};

// The points p with dot(p, normal) = distance; the inside is where dot(p, normal) < distance.
struct Plane {
    glm::dvec3 normal{0, 1, 0};
    double distance = 0.0;
};

using Shape = std::variant<Sphere, Plane>;

}  // namespace povtrace
