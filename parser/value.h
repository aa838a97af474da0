#pragma once
// What an SDL expression evaluates to. POV-Ray promotes a float to a vector or colour where one is
// expected (2 becomes <2,2,2>), so every value can be read as any of the three.

#include "scene/color.h"

#include <glm/vec3.hpp>

namespace povtrace {

struct Value {
    enum class Kind { Float, Vector, Color } kind = Kind::Float;
    double number = 0.0;
    glm::dvec3 vector{0.0};
    Color color;

    static Value fromFloat(double f) { return {Kind::Float, f, glm::dvec3(f), Color{glm::dvec3(f), f, f}}; }
    static Value fromVector(glm::dvec3 v) { return {Kind::Vector, v.x, v, Color{v, 0, 0}}; }
    static Value fromColor(Color c) { return {Kind::Color, c.rgb.r, c.rgb, c}; }
};

}  // namespace povtrace
