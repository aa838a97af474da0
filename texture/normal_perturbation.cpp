#include "texture/normal_perturbation.h"

#include "scene/noise.h"
#include "texture/blend_search.h"
#include "texture/image_lookup.h"
#include "texture/pattern_bumps.h"
#include "texture/pattern_value.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>

namespace povtrace {

namespace {

constexpr double kNormalEpsilon = 1e-10;  // POV-Ray's EPSILON

// The tetrahedron POV-Ray samples a pattern's slope on.
constexpr glm::dvec3 kPyramid[4] = {{0.942809041, -0.333333333, 0.0},
                                    {-0.471404521, -0.333333333, 0.816496581},
                                    {-0.471404521, -0.333333333, -0.816496581},
                                    {0.0, 1.0, 0.0}};

bool hasOwnNormalFunction(PatternKind kind) {
    switch (kind) {
    case PatternKind::Bumps: case PatternKind::Dents: case PatternKind::Wrinkles: case PatternKind::BumpMap:
    case PatternKind::Ripples: case PatternKind::Waves: case PatternKind::Quilted: return true;
    default: return false;
    }
}

double hermiteCubic(double t, const glm::dvec2& a, const glm::dvec2& b) {
    const double tt = t * t, ttt = tt * t;
    return ttt * (a[1] + b[1] + 2.0 * (a[0] - b[0])) - tt * (2.0 * a[1] + b[1] + 3.0 * (a[0] - b[0])) + t * a[1] + a[0];
}

// A slope_map turns the pattern's value into a height along a curve of given slopes.
double slopeMapped(double value, const SlopeMap* map) {
    if (!map || map->entries.empty()) return value;
    const auto neighbours = blendNeighbours(map->entries, value);
    const glm::dvec2& current = map->entries[neighbours.second].item;
    if (neighbours.first == neighbours.second) return current[0];
    return hermiteCubic(blendFraction(map->entries, neighbours, value), map->entries[neighbours.first].item, current);
}

glm::dvec3 wrinkles(const glm::dvec3& p) {
    glm::dvec3 sum(0.0);
    double scale = 1.0;
    for (int i = 0; i < 10; ++i, scale *= 2.0) sum += glm::abs(dnoise(p * scale) / scale);
    return sum;
}

// bump_map: the picture's grey levels (or, with use_index, its palette indices) as heights. The pixel
// at the point and the two diagonally below it, one to each side, span a small triangle whose normal
// tilts the surface's, in a frame whose second axis is the surface normal and whose first lies across
// it and the y axis.
glm::dvec3 bumpMapped(const Normal& normal, const glm::dvec3& local, const glm::dvec3& n, const LookupSettings& scene) {
    const ImageMap& image = normal.pattern.parameters->image;
    const LookupSettings settings = dataLookup(image, scene);  // heights are data, not colour
    if (!image.picture || image.picture->width == 0) return n;
    const std::optional<glm::dvec2> at = imagePosition(image, local);
    if (!at) return n;
    const double width = image.picture->width, height = image.picture->height;
    const auto wrapped = [](double v, double size) { return v < 0.0 ? v + size : v >= size ? v - size : v; };
    // use_index: a palette picture gives its indices as heights (0 to 255).
    const bool byIndex = image.use == ImageMap::Use::Index && image.paletteIndices;
    const auto elevation = [&](double x, double y) {
        if (byIndex) return normal.amount * *imageIndexSample(image, x, y);
        const Color c = imageSample(image, x, y, settings);
        return normal.amount * (0.297 * c.rgb.r + 0.589 * c.rgb.g + 0.114 * c.rgb.b);
    };
    const double x = at->x, y = wrapped(at->y + 1.0, height);
    const glm::dvec3 centre(0, elevation(x, at->y), 0);
    const glm::dvec3 left(-1, elevation(wrapped(x - 1.0, width), y), 1);
    const glm::dvec3 right(1, elevation(wrapped(x + 1.0, width), y), 1);
    const glm::dvec3 bump = glm::normalize(glm::cross(right - left, centre - left));
    glm::dvec3 up = n, across = glm::cross(n, glm::dvec3(0, 1, 0));
    double length = glm::length(across);
    if (length < kNormalEpsilon) {
        up = glm::dvec3(0, std::abs(n.y - 1.0) < kNormalEpsilon ? 1.0 : -1.0, 0);
        across = glm::dvec3(1, 0, 0);
        length = 1.0;
    }
    across /= length;
    const glm::dvec3 depth = glm::normalize(glm::cross(across, up));
    return across * bump.x + up * bump.y - depth * bump.z;
}

// The bent normal, in the pattern's space.
glm::dvec3 bend(const Normal& normal, const glm::dvec3& local, glm::dvec3 n, const LookupSettings& settings) {
    const Pattern& pattern = normal.pattern;
    switch (pattern.kind) {
    case PatternKind::Bumps: return n + normal.amount * dnoise(local);
    case PatternKind::Dents: {
        const double depth = noise(local, pattern.noiseGenerator != 0 ? pattern.noiseGenerator : settings.noiseGenerator);
        return n + (depth * depth * depth * normal.amount) * dnoise(local);
    }
    case PatternKind::Wrinkles: return n + normal.amount * wrinkles(local);
    case PatternKind::BumpMap: return bumpMapped(normal, local, n, settings);
    case PatternKind::Ripples: return n + ripplesBump(pattern, normal.amount, local, waveSourcesOf(settings));
    case PatternKind::Waves: return n + wavesBump(pattern, normal.amount, local, waveSourcesOf(settings));
    case PatternKind::Quilted: return n + quiltedBump(pattern, normal.amount, local);
    default: break;
    }
    const double amount = normal.amount * -5.0 * (0.02 / normal.accuracy);
    const SlopeMap* slopes = std::get_if<SlopeMap>(&normal.map);
    for (const glm::dvec3& corner : kPyramid) {
        const double height = slopeMapped(patternValue(pattern, local + normal.accuracy * corner, settings), slopes);
        n += (height * amount) * corner;
    }
    return n;
}

bool readsSurface(PatternKind kind) { return kind == PatternKind::Slope || kind == PatternKind::Aoi; }

}  // namespace

// Normals go into a pattern's space by the transposed matrix of each transformation, newest first,
// and come back by the transposed inverse, oldest first (POV-Ray's Warp_Normal and UnWarp_Normal).
// Normalising on the way in and out makes the bumps scale with the object; no_bump_scale keeps
// their size.
glm::dvec3 intoPatternSpace(const Pattern& pattern, glm::dvec3 n) {
    if (!pattern.noBumpScale) n = glm::normalize(n);
    for (auto warp = pattern.warps->warps.rbegin(); warp != pattern.warps->warps.rend(); ++warp)
        if (const auto* t = std::get_if<TransformWarp>(&*warp)) n = glm::transpose(glm::dmat3(t->transform.matrix)) * n;
    return pattern.noBumpScale ? n : glm::normalize(n);
}

glm::dvec3 outOfPatternSpace(const Pattern& pattern, glm::dvec3 n) {
    for (const auto& warp : pattern.warps->warps)
        if (const auto* t = std::get_if<TransformWarp>(&warp)) n = glm::transpose(glm::dmat3(t->transform.inverse)) * n;
    return glm::normalize(n);
}

std::string unevaluatedPart(const Normal& normal) {
    // The perturbation looks its patterns up without the surface, which slope and aoi read.
    if (readsSurface(normal.pattern.kind)) return patternName(normal.pattern.kind);
    if (const auto* map = std::get_if<NormalMap>(&normal.map)) {
        if (std::string part = unevaluatedPart(normal.pattern); !part.empty()) return part;
        for (const auto& entry : map->entries)
            if (entry.item)
                if (std::string part = unevaluatedPart(*entry.item); !part.empty()) return part;
        return {};
    }
    if (hasOwnNormalFunction(normal.pattern.kind)) return {};
    return unevaluatedPart(normal.pattern);
}

glm::dvec3 perturbedNormal(const Normal& normal, const glm::dvec3& point, const glm::dvec3& surfaceNormal,
                           const LookupSettings& settings, const SurfacePoint* surface) {
    const Pattern& pattern = normal.pattern;
    const auto* map = std::get_if<NormalMap>(&normal.map);
    if (pattern.kind == PatternKind::UvMapping) {
        if (!surface || !map || map->entries.empty() || !map->entries[0].item) return surfaceNormal;
        const glm::dvec3 warped = intoPatternSpace(pattern, surfaceNormal);
        return outOfPatternSpace(pattern, perturbedNormal(*map->entries[0].item, uvPoint(*surface), warped, settings, surface));
    }
    const glm::dvec3 local = patternPoint(pattern, point);
    if (pattern.kind == PatternKind::Average) {
        // The weighted mean of what each entry makes of the normal. POV-Ray keeps the weights and
        // their total in single precision.
        const glm::dvec3 warped = intoPatternSpace(pattern, surfaceNormal);
        if (!map || map->entries.empty()) return outOfPatternSpace(pattern, warped);
        glm::dvec3 sum(0.0);
        float total = 0.0f;
        for (const auto& entry : map->entries) {
            const float weight = float(entry.value);
            const glm::dvec3 bent = entry.item ? perturbedNormal(*entry.item, local, warped, settings, surface) : warped;
            sum += double(weight) * bent;
            total += weight;
        }
        return outOfPatternSpace(pattern, sum / double(total));
    }
    if (map && !map->entries.empty()) {
        const double value = patternValue(pattern, local, settings);
        const auto neighbours = blendNeighbours(map->entries, value);
        const glm::dvec3 warped = intoPatternSpace(pattern, surfaceNormal);
        auto entryNormal = [&](std::size_t i) {
            const auto& item = map->entries[i].item;
            return item ? perturbedNormal(*item, local, warped, settings, surface) : warped;
        };
        glm::dvec3 n = entryNormal(neighbours.second);
        if (neighbours.first != neighbours.second) {
            const double w = blendFraction(map->entries, neighbours, value);
            n = (1.0 - w) * entryNormal(neighbours.first) + w * n;
        }
        return outOfPatternSpace(pattern, n);
    }
    return outOfPatternSpace(pattern, bend(normal, local, intoPatternSpace(pattern, surfaceNormal), settings));
}

}  // namespace povtrace
