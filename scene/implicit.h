#pragma once
// The shapes POV-Ray finds by evaluating functions: isosurface, parametric and julia_fractal.
// Each holds its compiled functions and every parameter, with POV-Ray 3.7's defaults.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

namespace povtrace {

class Function;
struct FunctionContext;

// contained_by { box { A, B } } or contained_by { sphere { C, R } }.
struct Container {
    bool sphere = false;
    glm::dvec3 corner1{-1.0}, corner2{1.0};  // box
    glm::dvec3 center{0.0};                  // sphere
    double radius = 1.0;
};

// The max_gradient that `evaluate` has raised while rendering, shared by the rendering threads and by
// the copies of one isosurface: each ray starts from it, and it only grows (as POV-Ray's does; which
// rays see which value depends on the order they are traced in, there as here).
struct AdaptedGradient {
    std::atomic<double> value{0.0};
    void raise(double to) {
        double now = value.load(std::memory_order_relaxed);
        while (now < to && !value.compare_exchange_weak(now, to, std::memory_order_relaxed)) {}
    }
};

struct Isosurface {
    // The surface is where function(x, y, z) = threshold; the inside is where it is below.
    std::shared_ptr<const Function> function;
    // What the function reads of the scene (the noise generator). Shared with the parser, which
    // fills it in at the end of the scene, since global_settings may come after the shape.
    std::shared_ptr<const FunctionContext> context;
    Container containedBy;
    double threshold = 0.0;
    double accuracy = 0.001;
    double maxGradient = 1.1;
    // evaluate P0, P1, P2: adapt max_gradient while rendering.
    std::optional<glm::dvec3> evaluate;
    std::shared_ptr<AdaptedGradient> adaptedGradient;  // with evaluate: starts at max_gradient
    bool open = false;  // the container's surface is not drawn
    int maxTrace = 1;  // how many surface crossings one ray looks for; all_intersections sets 10
};

// precompute's table: bounds on x, y and z over the pieces of the (u, v) domain that the search
// splits it into, numbered as a binary heap (the whole domain is 1, piece n's halves 2n and 2n + 1).
struct ParametricTable {
    int depth = 0;  // pieces 1 .. 2^depth - 1 are tabulated
    // Per axis: empty when not asked for, else indexed by piece number.
    std::array<std::vector<double>, 3> low, high;
};

struct Parametric {
    // The surface's points are (x(u, v), y(u, v), z(u, v)) over the uvMin..uvMax rectangle; the
    // functions read u and v as their x and y.
    std::array<std::shared_ptr<const Function>, 3> functions;
    std::shared_ptr<const FunctionContext> context;  // as the isosurface's
    glm::dvec2 uvMin{0.0}, uvMax{1.0};
    Container containedBy;
    double maxGradient = 1.0;
    double accuracy = 0.001;
    // precompute DEPTH, x, y, z: which of the three functions are tabulated, to what depth.
    int precomputeDepth = 0;
    bool precomputeX = false, precomputeY = false, precomputeZ = false;
    std::shared_ptr<const ParametricTable> table;  // filled in from the above at the end of the shape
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
