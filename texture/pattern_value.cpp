#include "texture/pattern_value.h"

#include "scene/function.h"
#include "texture/image_lookup.h"
#include "texture/pattern_functions.h"
#include "texture/pigment_color.h"
#include "texture/waveforms.h"

#include <cmath>

namespace povtrace {

namespace {

// The function of each pattern that has one yet; null for the others.
PatternFunction functionOf(PatternKind kind) {
    switch (kind) {
    case PatternKind::Agate: return agatePattern;
    case PatternKind::Aoi: return aoiPattern;
    case PatternKind::Boxed: return boxedPattern;
    case PatternKind::Bozo: case PatternKind::Spotted: case PatternKind::Bumps: return noisePattern;
    case PatternKind::Brick: return brickPattern;
    case PatternKind::Cells: return cellsPattern;
    case PatternKind::Checker: case PatternKind::Tiles: return checkerPattern;
    case PatternKind::Crackle: return cracklePattern;
    case PatternKind::Cubic: return cubicPattern;
    case PatternKind::Cylindrical: return cylindricalPattern;
    case PatternKind::DensityFile: return densityFilePattern;
    case PatternKind::Dents: return dentsPattern;
    case PatternKind::Function: return functionPattern;
    case PatternKind::Gradient: return gradientPattern;
    case PatternKind::Granite: return granitePattern;
    case PatternKind::Hexagon: return hexagonPattern;
    case PatternKind::ImagePattern: return imagePattern;
    case PatternKind::Julia: return juliaPattern;
    case PatternKind::Leopard: return leopardPattern;
    case PatternKind::Magnet: return magnetPattern;
    case PatternKind::Mandel: return mandelPattern;
    case PatternKind::Marble: return marblePattern;
    case PatternKind::Object: return objectPattern;
    case PatternKind::Onion: return onionPattern;
    case PatternKind::PigmentPattern: return pigmentPattern;
    case PatternKind::Planar: return planarPattern;
    case PatternKind::Quilted: return quiltedPattern;
    case PatternKind::Radial: return radialPattern;
    case PatternKind::Ripples: return ripplesPattern;
    case PatternKind::Slope: return slopePattern;
    case PatternKind::Spherical: return sphericalPattern;
    case PatternKind::Spiral1: return spiral1Pattern;
    case PatternKind::Spiral2: return spiral2Pattern;
    case PatternKind::Square: return squarePattern;
    case PatternKind::Tiling: return tilingPattern;
    case PatternKind::Triangular: return triangularPattern;
    case PatternKind::Waves: return wavesPattern;
    case PatternKind::Wood: return woodPattern;
    case PatternKind::Wrinkles: return wrinklesPattern;
    default: return nullptr;
    }
}

// Patterns looked up elsewhere (image_map and material_map by texture/image_lookup.h, average and
// uv_mapping by the pigment, normal or texture itself) or with no value at all.
bool evaluatedElsewhere(PatternKind kind) {
    switch (kind) {
    case PatternKind::None: case PatternKind::Plain: case PatternKind::ImageMap: case PatternKind::Average:
    case PatternKind::MaterialMap: case PatternKind::UvMapping:
        return true;
    default: return false;
    }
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
    switch (pattern.kind) {
    case PatternKind::Function:
        if (!pattern.parameters->function) return "function";
        if (!pattern.parameters->function->supported()) return "function patterns built on pattern or pigment functions";
        return {};
    case PatternKind::PigmentPattern:
        if (!pattern.parameters->pigment) return "pigment_pattern";
        return unevaluatedPart(*pattern.parameters->pigment);
    case PatternKind::ImagePattern: return unevaluatedPart(pattern.parameters->image);
    case PatternKind::DensityFile: return pattern.parameters->densityGrid ? "" : "density_file";
    default: return {};
    }
}

double patternValue(const Pattern& pattern, const glm::dvec3& point, const LookupSettings& settings,
                    const SurfacePoint* surface) {
    const PatternFunction function = functionOf(pattern.kind);
    if (!function) return 0.0;
    PatternLookup lookup;
    lookup.noiseGenerator = pattern.noiseGenerator != 0 ? pattern.noiseGenerator : settings.noiseGenerator;
    lookup.settings = &settings;
    lookup.surface = surface;
    return shaped(pattern, function(pattern, point, lookup));
}

}  // namespace povtrace
