#pragma once
// Surface appearance: what colour a point is (pigment) and how it answers light (finish).
// Defaults are POV-Ray 3.7's.

#include "scene/color.h"

namespace povtrace {

struct Pigment {
    Color color{glm::dvec3(0.0)};  // POV-Ray's default pigment is black
};

struct Finish {
    double ambient = 0.1;
    double diffuse = 0.6;
};

struct Texture {
    Pigment pigment;
    Finish finish;
};

}  // namespace povtrace
