#include "texture/pigment_color.h"

#include "texture/default_maps.h"
#include "texture/image_lookup.h"
#include "texture/pattern_value.h"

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

// POV-Ray keeps map values in single precision: an entry at 0.3 sits at float(0.3).
double entryValue(double value) { return double(float(value)); }

// The two entries around `value`: equal when it falls on one, or beyond either end.
template <typename Entries>
std::pair<std::size_t, std::size_t> search(const Entries& entries, double value) {
    const std::size_t last = entries.size() - 1;
    if (value >= entryValue(entries[last].value)) return {last, last};
    std::size_t previous = 0, current = 0;
    while (value > entryValue(entries[current].value)) previous = current++;
    if (value == entryValue(entries[current].value)) previous = current;
    return {previous, current};
}

template <typename Entries, typename ColorOf>
Color lookUp(const Entries& entries, double value, ColorOf colorOf) {
    const auto [previous, current] = search(entries, value);
    const Color at = colorOf(entries[current].item);
    if (previous == current) return at;
    const double from = entryValue(entries[previous].value), to = entryValue(entries[current].value);
    return mix(colorOf(entries[previous].item), at, (value - from) / (to - from));
}

Color colorAt(const Pigment& pigment, const glm::dvec3& point, const LookupSettings& settings);

// The colour of entry `index` of a tiling's list, or the default colour where the list stops short.
template <typename Entries, typename ColorOf>
std::optional<Color> listEntry(const Entries& entries, double value, ColorOf colorOf) {
    for (const auto& entry : entries)
        if (entry.value == value) return colorOf(entry.item);
    return std::nullopt;
}

Color colorAt(const Pigment& pigment, const glm::dvec3& point, const LookupSettings& settings) {
    switch (pigment.pattern.kind) {
    case PatternKind::None: return Color{};
    case PatternKind::Plain: return pigment.color;
    default: break;
    }
    const Pattern& pattern = pigment.pattern;
    const glm::dvec3 p = patternPoint(pattern, point);
    if (pattern.kind == PatternKind::ImageMap) {
        // Outside a `once` image the pigment is clear.
        const std::optional<Color> color = imageColor(pattern.image, p, settings);
        return color ? *color : Color{glm::dvec3(1.0), 0.0, 1.0};
    }
    const double value = patternValue(pattern, p);
    // What a pigment map holds is looked up at the point in this pattern's space.
    auto subPigment = [&p, &settings](const std::shared_ptr<const Pigment>& item) {
        return item ? colorAt(*item, p, settings) : Color{};
    };
    auto plain = [](const Color& c) { return c; };
    const ColorMap& defaults = defaultColorMap(pattern.kind);
    if (isList(pattern.kind)) {
        std::optional<Color> found;
        if (const auto* map = std::get_if<ColorMap>(&pigment.map)) found = listEntry(map->entries, value, plain);
        if (const auto* map = std::get_if<PigmentMap>(&pigment.map)) found = listEntry(map->entries, value, subPigment);
        return found ? *found : lookUp(defaults.entries, value, plain);
    }
    if (const auto* map = std::get_if<ColorMap>(&pigment.map); map && !map->entries.empty())
        return lookUp(map->entries, value, plain);
    if (const auto* map = std::get_if<PigmentMap>(&pigment.map); map && !map->entries.empty())
        return lookUp(map->entries, value, subPigment);
    return lookUp(defaults.entries, value, plain);
}

}  // namespace

std::string unevaluatedPart(const Pigment& pigment) {
    if (std::string part = unevaluatedPart(pigment.pattern); !part.empty()) return part;
    if (pigment.pattern.kind == PatternKind::ImageMap)
        if (std::string part = unevaluatedPart(pigment.pattern.image); !part.empty()) return part;
    if (std::holds_alternative<DensityMap>(pigment.map)) return "density_map";
    if (const auto* map = std::get_if<PigmentMap>(&pigment.map)) {
        for (const auto& entry : map->entries)
            if (entry.item)
                if (std::string part = unevaluatedPart(*entry.item); !part.empty()) return part;
    }
    return {};
}

Color pigmentColor(const Pigment& pigment, const glm::dvec3& point, const LookupSettings& settings) {
    if (!unevaluatedPart(pigment).empty()) return Color{};
    return colorAt(pigment, point, settings);
}

}  // namespace povtrace
