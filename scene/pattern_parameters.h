#pragma once
// The parameters that only some pattern kinds take (a Pattern holds them through a copy-on-write
// handle, see scene/pattern.h). Each field names its keyword; defaults are POV-Ray 3.7's.

#include "scene/image_map.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace povtrace {

class Function;
struct Pigment;
struct SceneObject;

struct CrackleParameters {
    glm::dvec3 form{-1, 1, 0};
    double metric = 2.0;
    double offset = 0.0;
    bool solid = false;
};

// mandel N, julia <c>, N, magnet 1|2 mandel|julia ...
struct FractalParameters {
    int iterations = 0;
    int exponent = 2;        // julia and mandel; magnet has none
    glm::dvec2 juliaCoordinate{0.0};
    int magnetType = 1;      // magnet 1 or 2
    bool magnetJulia = false;
    int interiorType = 0;    // interior N, F
    double interiorFactor = 1.0;
    int exteriorType = 1;    // exterior N, F
    double exteriorFactor = 1.0;
};

struct BrickParameters {
    glm::dvec3 size{8.0, 3.0, 4.5};
    double mortar = 0.5;
};

struct FacetsParameters {
    double size = 0.1;
    double coords = 0.0;
    double metric = 2.0;
};

// slope V | slope { [point_at] V [, low, high] [altitude V [, low, high]] }
struct SlopeParameters {
    glm::dvec3 slope{0.0};
    glm::dvec2 slopeRange{0.0};  // low, high
    glm::dvec3 altitude{0.0};
    glm::dvec2 altitudeRange{0.0};
    bool pointAt = false;
};

struct PavementParameters {
    int sides = 3;
    int tiles = 1;
    int pattern = 1;
    int exterior = 0;
    int interior = 0;
    int form = 0;
};

// density_file df3 "name": the file's grid of values, x running fastest, then y, then z, as stored
// (8, 16 or 32 bits each); a value's density is value / maximum.
struct DensityGrid {
    int sizeX = 0, sizeY = 0, sizeZ = 0;
    std::vector<std::uint32_t> values;
    double maximum = 255.0;  // 255, 65535 or 4294967295, by the file's value size
};

struct PatternParameters {
    glm::dvec3 gradient{0.0};  // gradient V, normalised
    int arms = 0;              // spiral1 N, spiral2 N
    double agateTurbulence = 1.0;
    double control0 = 1.0, control1 = 1.0;  // quilted
    int tilingNumber = 1;                   // tiling N
    CrackleParameters crackle;
    FractalParameters fractal;
    BrickParameters brick;
    FacetsParameters facets;
    SlopeParameters slope;
    PavementParameters pavement;
    ImageMap image;                     // image_map, bump_map, image_pattern, material_map
    std::string densityFile;            // density_file df3 "name"
    std::shared_ptr<const DensityGrid> densityGrid;  // the file's values; none: it could not be read
    int densityInterpolation = 0;       // interpolate N, for density_file
    std::shared_ptr<const Function> function;    // function { }
    std::shared_ptr<const Pigment> pigment;      // pigment_pattern { }
    std::shared_ptr<const SceneObject> object;   // object { } pattern
};

}  // namespace povtrace
