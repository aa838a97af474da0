#include "texture/pattern_value.h"

#include "texture/pattern_functions.h"
#include "texture/waveforms.h"

#include <cmath>

namespace povtrace {

namespace {

// The function of each pattern that has one yet; null for the others.
PatternFunction functionOf(PatternKind kind) {
    switch (kind) {
    case PatternKind::Agate: return agatePattern;
    case PatternKind::Boxed: return boxedPattern;
    case PatternKind::Bozo: case PatternKind::Spotted: case PatternKind::Bumps: return noisePattern;
    case PatternKind::Brick: return brickPattern;
    case PatternKind::Cells: return cellsPattern;
    case PatternKind::Checker: return checkerPattern;
    case PatternKind::Crackle: return cracklePattern;
    case PatternKind::Cubic: return cubicPattern;
    case PatternKind::Cylindrical: return cylindricalPattern;
    case PatternKind::Dents: return dentsPattern;
    case PatternKind::Gradient: return gradientPattern;
    case PatternKind::Granite: return granitePattern;
    case PatternKind::Hexagon: return hexagonPattern;
    case PatternKind::Leopard: return leopardPattern;
    case PatternKind::Marble: return marblePattern;
    case PatternKind::Onion: return onionPattern;
    case PatternKind::Planar: return planarPattern;
    case PatternKind::Quilted: return quiltedPattern;
    case PatternKind::Radial: return radialPattern;
    case PatternKind::Ripples: return ripplesPattern;
    case PatternKind::Spherical: return sphericalPattern;
    case PatternKind::Spiral1: return spiral1Pattern;
    case PatternKind::Spiral2: return spiral2Pattern;
    case PatternKind::Square: return squarePattern;
    case PatternKind::Triangular: return triangularPattern;
    case PatternKind::Waves: return wavesPattern;
    case PatternKind::Wood: return woodPattern;
    case PatternKind::Wrinkles: return wrinklesPattern;
    default: return nullptr;
    }
}

// Patterns looked up elsewhere (image_map by texture/image_lookup.h) or with no value at all.
bool evaluatedElsewhere(PatternKind kind) {
    return kind == PatternKind::None || kind == PatternKind::Plain || kind == PatternKind::ImageMap;
}

// frequency, phase and the wave type, in POV-Ray's order.
double shaped(const Pattern& pattern, double value) {
    // POV-Ray wraps just beyond 1, so that a ramp reaches its map's last entry.
    if (pattern.frequency != 0.0) value = std::fmod(value * pattern.frequency + pattern.phase, 1.00001);
    if (value < 0.0) value -= std::floor(value);  // negative frequencies
    switch (pattern.wave) {
    case WaveType::Ramp: break;
    case WaveType::Sine: value = (1.0 + cycloidal(value)) * 0.5; break;
    case WaveType::Triangle: value = triangleWave(value); break;
    case WaveType::Scallop: value = std::fabs(cycloidal(value * 0.5)); break;
    case WaveType::Cubic: value = value * value * ((-2.0 * value) + 3.0); break;
    case WaveType::Poly: value = std::pow(value, pattern.waveExponent); break;
    }
    return value;
}

}  // namespace

const char* patternName(PatternKind kind) {
    static constexpr const char* names[] = {
        "none", "plain", "agate", "aoi", "average", "boxed", "bozo", "brick", "bumps", "cells", "checker",
        "crackle", "cubic", "cylindrical", "density_file", "dents", "facets", "function", "gradient", "granite",
        "hexagon", "image_map", "bump_map", "image_pattern", "julia", "mandel", "magnet", "leopard", "marble",
        "object", "onion", "pavement", "pigment_pattern", "planar", "quilted", "radial", "ripples", "slope",
        "spherical", "spiral1", "spiral2", "spotted", "square", "tiling", "triangular", "waves", "wood",
        "wrinkles", "uv_mapping", "tiles", "material_map"};
    static_assert(std::size(names) == std::size_t(PatternKind::MaterialMap) + 1);
    return names[std::size_t(kind)];
}

std::string unevaluatedPart(const Pattern& pattern) {
    if (!evaluatedElsewhere(pattern.kind) && !functionOf(pattern.kind)) return patternName(pattern.kind);
    return {};
}

double patternValue(const Pattern& pattern, const glm::dvec3& point, const LookupSettings& settings) {
    const PatternFunction function = functionOf(pattern.kind);
    if (!function) return 0.0;
    PatternLookup lookup;
    lookup.noiseGenerator = pattern.noiseGenerator != 0 ? pattern.noiseGenerator : settings.noiseGenerator;
    lookup.settings = &settings;
    return shaped(pattern, function(pattern, point, lookup));
}

}  // namespace povtrace
