#pragma once
// How a surface answers light. Defaults are POV-Ray 3.7's.

#include "scene/boxed.h"
#include "scene/color.h"

#include <glm/vec3.hpp>

#include <optional>

namespace povtrace {

// Reflection as the finish's reflection { } block gives it; `reflection 0.3` is min = max = 0.3.
struct Reflection {
    glm::dvec3 minimum{0.0};
    glm::dvec3 maximum{0.0};
    double falloff = 1.0;
    double exponent = 1.0;
    double metallic = 0.0;
    bool fresnel = false;
};

// irid { AMOUNT [thickness F] [turbulence F] }
struct Iridescence {
    double amount = 0.0;
    double thickness = 0.0;
    double turbulence = 0.0;
};

// subsurface { [translucency C] [anisotropy C] }
struct Subsurface {
    glm::dvec3 translucency{0.0};
    glm::dvec3 anisotropy{0.0};
};

struct Finish {
    glm::dvec3 ambient{0.1};
    glm::dvec3 emission{0.0};
    double diffuse = 0.6;
    double backsideDiffuse = 0.0;  // `diffuse A, B`: B lights the side facing away
    double brilliance = 1.0;
    double phong = 0.0;
    double phongSize = 40.0;
    double specular = 0.0;
    double roughness = 0.05;
    double metallic = 0.0;
    double crand = 0.0;
    bool conserveEnergy = false;
    Reflection reflection;
    // Boxed: few finishes have them, and every texture has a finish.
    Boxed<Iridescence> iridescence;
    Boxed<Subsurface> subsurface;
    // ior, caustics and refraction written in a finish, as POV-Ray 3.1 scenes do; POV-Ray moves them
    // to the object's interior.
    std::optional<double> legacyIor;
    std::optional<double> legacyCaustics;
    std::optional<double> legacyRefraction;
};

}  // namespace povtrace
