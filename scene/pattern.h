#pragma once
// A pattern: a function from a point in space to a value from 0 to 1 (or an index, for checker, hexagon,
// brick and the other tilings), and what moves points before it is looked up. Pigments, normals,
// textures and media densities each have one; their maps give what each value looks like.
//
// Every pattern has its kind and modifiers inline; the parameters of particular kinds are in
// scene/pattern_parameters.h, so that the many patterns that take none stay small. Defaults are
// POV-Ray 3.7's.

#include "scene/copy_on_write.h"
#include "scene/pattern_parameters.h"
#include "scene/warp.h"

namespace povtrace {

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

struct Pattern {
    PatternKind kind = PatternKind::None;

    // What only some kinds take, shared by the copies of a pattern until one is changed: a pattern
    // copied into many textures (and every Pattern of a kind that takes none) holds one set, not one
    // each. Read through ->, change through edit().
    CopyOnWrite<PatternParameters> parameters;

    // Pattern modifiers. The warps are shared by copies too (most patterns have none, and a texture
    // copied to many objects keeps one chain until an object's transformation moves it).
    CopyOnWrite<WarpChain> warps;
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
