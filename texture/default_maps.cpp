#include "texture/default_maps.h"

namespace povtrace {

namespace {

ColorMap makeMap(std::initializer_list<std::pair<double, glm::dvec3>> entries) {
    ColorMap map;
    for (const auto& [value, rgb] : entries) map.entries.push_back({value, Color{rgb}});
    return map;
}

// All in one object, so that a lookup passes one initialisation guard rather than one per map.
struct DefaultMaps {
    ColorMap gray = makeMap({{0.0, {0, 0, 0}}, {1.0, {1, 1, 1}}});
    ColorMap bozo = makeMap({{0.4, {1, 1, 1}}, {0.4, {0, 1, 0}}, {0.6, {0, 1, 0}},
                             {0.6, {0, 0, 1}}, {0.8, {0, 0, 1}}, {0.8, {1, 0, 0}}});
    ColorMap wood = makeMap({{0.6, {0.666, 0.312, 0.2}}, {0.6, {0.4, 0.1333, 0.066}}});
    ColorMap mandel = makeMap({{0.001, {0, 0, 0}}, {0.001, {0, 1, 1}}, {0.012, {1, 1, 0}},
                               {0.015, {1, 0, 1}}, {0.1, {0, 1, 1}}});
    ColorMap agate = makeMap({{0.0, {1, 1, 1}}, {0.5, {0.95, 0.75, 0.5}}, {0.5, {0.9, 0.7, 0.5}},
                              {0.6, {0.9, 0.7, 0.4}}, {0.6, {1, 0.7, 0.4}}, {1.0, {0.6, 0.3, 0}}});
    ColorMap radial = makeMap({{0.0, {0, 1, 1}}, {0.333, {1, 1, 0}}, {0.666, {1, 0, 1}}, {1.0, {0, 1, 1}}});
    ColorMap marble = makeMap({{0.0, {0.9, 0.8, 0.8}}, {0.9, {0.9, 0.08, 0.08}}, {0.9, {0, 0, 0}}});
    ColorMap brick = makeMap({{0.0, {0.5, 0.5, 0.5}}, {1.0, {0.6, 0.15, 0.15}}});
    // Checker takes hexagon's first two colours.
    ColorMap hexagon = makeMap({{0.0, {0, 0, 1}}, {1.0, {0, 1, 0}}, {2.0, {1, 0, 0}}});
    ColorMap checker = makeMap({{0.0, {0, 0, 1}}, {1.0, {0, 1, 0}}});
    // Square and triangular take cubic's colours, as many as they have tiles.
    ColorMap cubic = makeMap({{0.0, {1, 0, 0}}, {1.0, {0, 1, 0}}, {1.0, {0, 0, 1}},
                              {1.0, {1, 1, 0}}, {1.0, {0, 1, 1}}, {2.0, {1, 0, 1}}});
    ColorMap square = makeMap({{0.0, {1, 0, 0}}, {1.0, {0, 1, 0}}, {1.0, {0, 0, 1}}, {1.0, {1, 1, 0}}});
};

}  // namespace

const ColorMap& defaultColorMap(const Pattern& pattern) {
    static const DefaultMaps maps;
    switch (pattern.kind) {
    case PatternKind::Bozo: return maps.bozo;
    case PatternKind::Brick: return maps.brick;
    case PatternKind::Wood: return maps.wood;
    // Only the classic exponent 2 mandel has its own map (POV-Ray's Mandel2Pattern).
    case PatternKind::Mandel: return pattern.parameters->fractal.exponent == 2 ? maps.mandel : maps.gray;
    case PatternKind::Radial: return maps.radial;
    case PatternKind::Agate: return maps.agate;
    case PatternKind::Marble: return maps.marble;
    case PatternKind::Hexagon: return maps.hexagon;
    case PatternKind::Square: return maps.square;
    case PatternKind::Triangular: case PatternKind::Cubic: return maps.cubic;
    case PatternKind::Checker: case PatternKind::Object: return maps.checker;
    default: return maps.gray;
    }
}

}  // namespace povtrace
