#include "texture/default_maps.h"

namespace povtrace {

namespace {

ColorMap makeMap(std::initializer_list<std::pair<double, glm::dvec3>> entries) {
    ColorMap map;
    for (const auto& [value, rgb] : entries) map.entries.push_back({value, Color{rgb}});
    return map;
}

}  // namespace

const ColorMap& defaultColorMap(const Pattern& pattern) {
    static const ColorMap gray = makeMap({{0.0, {0, 0, 0}}, {1.0, {1, 1, 1}}});
    static const ColorMap bozo = makeMap({{0.4, {1, 1, 1}}, {0.4, {0, 1, 0}}, {0.6, {0, 1, 0}},
                                          {0.6, {0, 0, 1}}, {0.8, {0, 0, 1}}, {0.8, {1, 0, 0}}});
    static const ColorMap wood = makeMap({{0.6, {0.666, 0.312, 0.2}}, {0.6, {0.4, 0.1333, 0.066}}});
    static const ColorMap mandel = makeMap({{0.001, {0, 0, 0}}, {0.001, {0, 1, 1}}, {0.012, {1, 1, 0}},
                                            {0.015, {1, 0, 1}}, {0.1, {0, 1, 1}}});
    static const ColorMap agate = makeMap({{0.0, {1, 1, 1}}, {0.5, {0.95, 0.75, 0.5}}, {0.5, {0.9, 0.7, 0.5}},
                                           {0.6, {0.9, 0.7, 0.4}}, {0.6, {1, 0.7, 0.4}}, {1.0, {0.6, 0.3, 0}}});
    static const ColorMap radial = makeMap({{0.0, {0, 1, 1}}, {0.333, {1, 1, 0}}, {0.666, {1, 0, 1}}, {1.0, {0, 1, 1}}});
    static const ColorMap marble = makeMap({{0.0, {0.9, 0.8, 0.8}}, {0.9, {0.9, 0.08, 0.08}}, {0.9, {0, 0, 0}}});
    static const ColorMap brick = makeMap({{0.0, {0.5, 0.5, 0.5}}, {1.0, {0.6, 0.15, 0.15}}});
    // Checker takes hexagon's first two colours.
    static const ColorMap hexagon = makeMap({{0.0, {0, 0, 1}}, {1.0, {0, 1, 0}}, {2.0, {1, 0, 0}}});
    static const ColorMap checker = makeMap({{0.0, {0, 0, 1}}, {1.0, {0, 1, 0}}});
    // Square and triangular take cubic's colours, as many as they have tiles.
    static const ColorMap cubic = makeMap({{0.0, {1, 0, 0}}, {1.0, {0, 1, 0}}, {1.0, {0, 0, 1}},
                                           {1.0, {1, 1, 0}}, {1.0, {0, 1, 1}}, {2.0, {1, 0, 1}}});
    static const ColorMap square = makeMap({{0.0, {1, 0, 0}}, {1.0, {0, 1, 0}}, {1.0, {0, 0, 1}}, {1.0, {1, 1, 0}}});
    switch (pattern.kind) {
    case PatternKind::Bozo: return bozo;
    case PatternKind::Brick: return brick;
    case PatternKind::Wood: return wood;
    // Only the classic exponent 2 mandel has its own map (POV-Ray's Mandel2Pattern).
    case PatternKind::Mandel: return pattern.parameters->fractal.exponent == 2 ? mandel : gray;
    case PatternKind::Radial: return radial;
    case PatternKind::Agate: return agate;
    case PatternKind::Marble: return marble;
    case PatternKind::Hexagon: return hexagon;
    case PatternKind::Square: return square;
    case PatternKind::Triangular: case PatternKind::Cubic: return cubic;
    case PatternKind::Checker: case PatternKind::Object: return checker;
    default: return gray;
    }
}

}  // namespace povtrace
