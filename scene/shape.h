#pragma once
// The geometric primitives, as plain data. The renderer knows how to intersect each one.

#include <glm/vec3.hpp>

#include <string>
#include <variant>
#include <vector>

namespace povtrace {

struct SceneObject;

struct Sphere {
    glm::dvec3 center{0.0};
    double radius = 1.0;
};

// The points p with dot(p, normal) = distance; the inside is where dot(p, normal) < distance.
struct Plane {
    glm::dvec3 normal{0, 1, 0};
    double distance = 0.0;
};

// union, merge, intersection, difference. A union's children are drawn as they are; the others need
// each child's inside, which the renderer does not have yet.
enum class CsgKind { Union, Merge, Intersection, Difference };
struct Csg {
    CsgKind kind = CsgKind::Union;
    std::vector<SceneObject> children;
};

// A shape the parser read but the scene model does not hold yet (box, cylinder, mesh...): kept so
// that the scene parses, and reported as not rendered.
struct UnmodelledShape {
    std::string keyword;
};

using Shape = std::variant<Sphere, Plane, Csg, UnmodelledShape>;

}  // namespace povtrace
