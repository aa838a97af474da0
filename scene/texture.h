#pragma once
// Surface appearance: what colour a point is (pigment) and how it answers light (finish).
// Defaults are POV-Ray 3.7's.

#include "scene/color.h"

namespace povtrace {

struct Pigment {
    Color color{glm::dvec3(0.0)};  // POV-Ray's default pigment is black
};

// Reflection as the finish's reflection { } block gives it; `reflection 0.3` is min = max = 0.3.
struct Reflection {
    glm::dvec3 minimum{0.0};
    glm::dvec3 maximum{0.0};
    double falloff = 1.0;
    double exponent = 1.0;
    double metallic = 0.0;
    bool fresnel = false;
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
};

struct Texture {
    Pigment pigment;
    Finish finish;
};

}  // namespace povtrace
