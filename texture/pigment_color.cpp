#include "texture/pigment_color.h"

#include "texture/blend_search.h"
#include "texture/default_maps.h"
#include "texture/image_lookup.h"
#include "texture/pattern_value.h"
#include "texture/warps.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace povtrace {

namespace {

// Entries of the tilings sit at their index; a list shorter than the tiling leaves the rest to the
// pattern's default colours.
bool isList(PatternKind kind) {
    switch (kind) {
    case PatternKind::Checker: case PatternKind::Hexagon: case PatternKind::Brick: case PatternKind::Square:
    case PatternKind::Triangular: case PatternKind::Cubic: case PatternKind::Object:
        return true;
    default: return false;
    }
}

Color mix(const Color& from, const Color& to, double fraction) {
    Color c;
    c.rgb = from.rgb + fraction * (to.rgb - from.rgb);
    c.filter = from.filter + fraction * (to.filter - from.filter);
    c.transmit = from.transmit + fraction * (to.transmit - from.transmit);
    return c;
}

template <typename Entries, typename ColorOf>
Color lookUp(const Entries& entries, double value, ColorOf colorOf) {
    const auto neighbours = blendNeighbours(entries, value);
    const Color at = colorOf(entries[neighbours.second].item);
    if (neighbours.first == neighbours.second) return at;
    return mix(colorOf(entries[neighbours.first].item), at, blendFraction(entries, neighbours, value));
}

Color colorAt(const Pigment& pigment, const glm::dvec3& point, const LookupSettings& settings, const SurfacePoint* surface);

// `average`: the map's entries weighted by their values (POV-Ray sums the weights in single precision).
template <typename Entries, typename ColorOf>
Color average(const Entries& entries, ColorOf colorOf) {
    Color sum;
    float total = 0.0f;
    for (const auto& entry : entries) {
        const Color c = colorOf(entry.item);
        const double weight = entryValue(entry.value);
        sum.rgb += weight * c.rgb;
        sum.filter += weight * c.filter;
        sum.transmit += weight * c.transmit;
        total += float(entry.value);
    }
    sum.rgb /= double(total);
    sum.filter /= double(total);
    sum.transmit /= double(total);
    return sum;
}

// The colour of entry `index` of a tiling's list, or the default colour where the list stops short.
template <typename Entries, typename ColorOf>
std::optional<Color> listEntry(const Entries& entries, double value, ColorOf colorOf) {
    for (const auto& entry : entries)
        if (entry.value == value) return colorOf(entry.item);
    return std::nullopt;
}

// Where the list stops short (or is not given), the pattern's default colours stand in by position:
// the default map's entry `index`, whatever value it sits at (cubic's are at 0, 1, 1, 1, 1, 2).
Color defaultListEntry(const ColorMap& defaults, double index) {
    const std::size_t last = defaults.entries.size() - 1;
    return defaults.entries[std::min(std::size_t(std::max(index, 0.0)), last)].item;
}

// A density_map holds densities as a pigment_map holds pigments, and is looked up the same way.
const std::vector<BlendMapEntry<std::shared_ptr<const Pigment>>>* subPigments(const Pigment& pigment) {
    if (const auto* map = std::get_if<PigmentMap>(&pigment.map)) return &map->entries;
    if (const auto* map = std::get_if<DensityMap>(&pigment.map)) return &map->entries;
    return nullptr;
}

Color colorAt(const Pigment& pigment, const glm::dvec3& point, const LookupSettings& settings, const SurfacePoint* surface) {
    switch (pigment.pattern.kind) {
    case PatternKind::None: return Color{};
    case PatternKind::Plain: return pigment.color;
    default: break;
    }
    const Pattern& pattern = pigment.pattern;
    if (pattern.kind == PatternKind::UvMapping) {
        // The item is looked up at the surface's (u, v), past this pigment's warps; where there is no
        // surface (POV-Ray refuses uv_mapping in pigment functions) there is no colour.
        const auto* map = std::get_if<PigmentMap>(&pigment.map);
        if (!surface || !map || map->entries.empty() || !map->entries[0].item) return Color{};
        return colorAt(*map->entries[0].item, uvPoint(*surface), settings, surface);
    }
    const glm::dvec3 p = patternPoint(pattern, point);
    if (pattern.kind == PatternKind::ImageMap) {
        // Outside a `once` image the pigment is clear.
        const std::optional<Color> color = imageColor(pattern.parameters->image, p, settings);
        return color ? *color : Color{glm::dvec3(1.0), 0.0, 1.0};
    }
    // What a pigment map holds is looked up at the point in this pattern's space.
    auto subPigment = [&p, &settings, surface](const std::shared_ptr<const Pigment>& item) {
        return item ? colorAt(*item, p, settings, surface) : Color{};
    };
    auto plain = [](const Color& c) { return c; };
    if (pattern.kind == PatternKind::Average) {
        if (const auto* entries = subPigments(pigment)) return average(*entries, subPigment);
        if (const auto* map = std::get_if<ColorMap>(&pigment.map)) return average(map->entries, plain);
        return Color{};
    }
    const double value = patternValue(pattern, p, settings, surface);
    if (isList(pattern.kind)) {
        std::optional<Color> found;
        if (const auto* map = std::get_if<ColorMap>(&pigment.map)) found = listEntry(map->entries, value, plain);
        if (const auto* entries = subPigments(pigment)) found = listEntry(*entries, value, subPigment);
        return found ? *found : defaultListEntry(defaultColorMap(pattern), value);
    }
    if (const auto* map = std::get_if<ColorMap>(&pigment.map); map && !map->entries.empty())
        return lookUp(map->entries, value, plain);
    if (const auto* entries = subPigments(pigment); entries && !entries->empty())
        return lookUp(*entries, value, subPigment);
    return lookUp(defaultColorMap(pattern).entries, value, plain);
}

}  // namespace

std::string unevaluatedPart(const Pigment& pigment) {
    if (std::string part = unevaluatedPart(pigment.pattern); !part.empty()) return part;
    if (pigment.pattern.kind == PatternKind::ImageMap)
        if (std::string part = unevaluatedPart(pigment.pattern.parameters->image); !part.empty()) return part;
    if (const auto* entries = subPigments(pigment)) {
        for (const auto& entry : *entries)
            if (entry.item)
                if (std::string part = unevaluatedPart(*entry.item); !part.empty()) return part;
    }
    return {};
}

std::optional<Color> findPigmentColor(const Pigment& pigment, const glm::dvec3& point, const LookupSettings& settings,
                                      const SurfacePoint* surface) {
    if (pigment.pattern.kind == PatternKind::ImageMap) {
        const glm::dvec3 p = patternPoint(pigment.pattern, point);
        if (!imageColor(pigment.pattern.parameters->image, p, settings)) return std::nullopt;
    }
    return colorAt(pigment, point, settings, surface);
}

Color pigmentColor(const Pigment& pigment, const glm::dvec3& point, const LookupSettings& settings,
                   const SurfacePoint* surface) {
    // A plain colour is always evaluated; the check costs more than the lookup itself.
    if (pigment.pattern.kind != PatternKind::Plain && !unevaluatedPart(pigment).empty()) return Color{};
    return colorAt(pigment, point, settings, surface);
}

Color pigmentColor(const Pigment& pigment, bool evaluable, const glm::dvec3& point, const LookupSettings& settings,
                   const SurfacePoint* surface) {
    if (pigment.pattern.kind != PatternKind::Plain && !evaluable) return Color{};
    return colorAt(pigment, point, settings, surface);
}

}  // namespace povtrace
