#pragma once
// The pattern functions, one per POV-Ray pattern, each giving the raw value at a point already in the
// pattern's space (before frequency, phase and the wave shape it). They all take the same arguments,
// so that pattern_value.cpp can keep them in one table; a function ignores what it does not need.
// Internal to the texture module.

#include "scene/pattern.h"
#include "texture/lookup_settings.h"
#include "texture/surface_point.h"

#include <glm/vec3.hpp>

namespace povtrace {

// What a pattern function may read besides its pattern and the point.
struct PatternLookup {
    int noiseGenerator = 2;  // the pattern's own, or else the scene's: 1, 2 or 3
    const LookupSettings* settings = nullptr;
    const SurfacePoint* surface = nullptr;  // none where the lookup has no intersection
};

using PatternFunction = double (*)(const Pattern&, const glm::dvec3&, const PatternLookup&);

// discrete_patterns.cpp: the tilings whose values are list indices.
double checkerPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double brickPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double hexagonPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double squarePattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double triangularPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double cubicPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);

// shape_patterns.cpp: distances and angles.
double gradientPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double boxedPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double cylindricalPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double sphericalPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double planarPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double onionPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double radialPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double leopardPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double quiltedPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
// The Bezier curve from 0 to 1 with control values c0 and c1, scaled by 1/sqrt(3/4): how far quilted
// shortens a point's offset from its cube's centre, for its pattern and its normal alike.
double quiltCubic(double t, double c0, double c1);

// noise_patterns.cpp: solid noise and turbulence.
double noisePattern(const Pattern&, const glm::dvec3&, const PatternLookup&);  // bozo, spotted, bumps
double dentsPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double granitePattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double wrinklesPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double agatePattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double marblePattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double woodPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double spiral1Pattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double spiral2Pattern(const Pattern&, const glm::dvec3&, const PatternLookup&);

// cell_patterns.cpp: random values per unit cube.
double cellsPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double cracklePattern(const Pattern&, const glm::dvec3&, const PatternLookup&);

// wave_patterns.cpp: sine waves from fixed sources.
double ripplesPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double wavesPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);

// fractal_patterns.cpp: escape-time fractals in the x-y plane.
double mandelPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double juliaPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double magnetPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);

// tiling_pattern.cpp (with penrose_tiling.cpp): tiling N.
double tilingPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);

// lookup_patterns.cpp: patterns that look something else up.
double functionPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double pigmentPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double imagePattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double objectPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double densityFilePattern(const Pattern&, const glm::dvec3&, const PatternLookup&);

// surface_patterns.cpp: patterns of the surface's orientation.
double slopePattern(const Pattern&, const glm::dvec3&, const PatternLookup&);
double aoiPattern(const Pattern&, const glm::dvec3&, const PatternLookup&);

}  // namespace povtrace
