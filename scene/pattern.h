#pragma once
// A pattern: a function from a point in space to a value from 0 to 1 (or an index, for checker, hexagon,
// brick and the other tilings), and what moves points before it is looked up. Pigments, normals,
// textures and media densities each have one; their maps give what each value looks like.
//
// Parameters live with the patterns that take them; each field names its keyword. Defaults are
// POV-Ray 3.7's.

#include "scene/image_map.h"
#include "scene/warp.h"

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

enum class PatternKind {
    None,   // no pattern given (a pigment with nothing in it)
    Plain,  // a pigment that is a colour, a texture of pigment, normal and finish
    Agate, Aoi, Average, Boxed, Bozo, Brick, Bumps, Cells, Checker, Crackle, Cubic, Cylindrical, DensityFile,
    Dents, Facets, Function, Gradient, Granite, Hexagon, ImageMap, BumpMap, ImagePattern, Julia, Mandel,
    Magnet, Leopard, Marble, Object, Onion, Pavement, PigmentPattern, Planar, Quilted, Radial, Ripples,
    Slope, Spherical, Spiral1, Spiral2, Spotted, Square, Tiling, Triangular, Waves, Wood, Wrinkles,
    UvMapping,  // uv_mapping ITEM: the item looked up at the surface's (u, v)
    Tiles,      // texture { tiles { ... tile2 ... } }: a checker of textures
    MaterialMap,
};

// How a pattern's value is shaped before its map is looked up.
enum class WaveType { Ramp, Triangle, Sine, Scallop, Cubic, Poly };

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

struct Pattern {
    PatternKind kind = PatternKind::None;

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

    // Pattern modifiers.
    WarpChain warps;
    double frequency = 1.0;
    double phase = 0.0;
    WaveType wave = WaveType::Ramp;
    double waveExponent = 1.0;  // poly_wave F
    int noiseGenerator = 0;     // 0: the scene's (global_settings) generator
    bool noBumpScale = false;
};

inline Pattern makePattern(PatternKind kind) {
    Pattern pattern;
    pattern.kind = kind;
    return pattern;
}

}  // namespace povtrace
