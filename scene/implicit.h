#pragma once
// The shapes POV-Ray finds by evaluating functions: isosurface, parametric and julia_fractal.
// Their functions themselves are not held yet (user functions come with the function module); every
// other parameter is, with POV-Ray 3.7's defaults.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>

namespace povtrace {

// contained_by { box { A, B } } or contained_by { sphere { C, R } }.
struct Container {
    bool sphere = false;
    glm::dvec3 corner1{-1.0}, corner2{1.0};  // box
    glm::dvec3 center{0.0};                  // sphere
    double radius = 1.0;
};

struct Isosurface {
    Container containedBy;
    double threshold = 0.0;
    double accuracy = 0.001;
    double maxGradient = 1.1;
    // evaluate P0, P1, P2: adapt max_gradient while rendering.
    std::optional<glm::dvec3> evaluate;
    bool open = false;  // the container's surface is not drawn
    int maxTrace = 1;
    bool allIntersections = false;
};

struct Parametric {
    glm::dvec2 uvMin{0.0}, uvMax{1.0};
    Container containedBy;
    double maxGradient = 1.0;
    double accuracy = 0.001;
    // precompute DEPTH, x, y, z: which of the three functions are tabulated, to what depth.
    int precomputeDepth = 0;
    bool precomputeX = false, precomputeY = false, precomputeZ = false;
};

enum class JuliaAlgebra { Quaternion, Hypercomplex };
enum class JuliaFunction {
    Sqr, Cube, Exp, Reciprocal, Sin, Asin, Sinh, Asinh, Cos, Acos, Cosh, Acosh, Tan, Atan, Tanh, Atanh, Ln, Pwr
};

struct JuliaFractal {
    glm::dvec4 parameter{0.0};
    JuliaAlgebra algebra = JuliaAlgebra::Quaternion;
    JuliaFunction function = JuliaFunction::Sqr;
    glm::dvec2 exponent{0.0};  // pwr <x, y>
    int maxIteration = 20;
    double precision = 20.0;
    // The 3-d slice of 4-d space: points p with dot(p, normal) = distance.
    glm::dvec4 sliceNormal{0, 0, 0, 1};
    double sliceDistance = 0.0;
};

}  // namespace povtrace
