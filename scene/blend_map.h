#pragma once
// A blend map: values from 0 to 1 along a pattern, each naming what the surface is at that value.
// color_map, pigment_map, normal_map, slope_map, texture_map and density_map are all blend maps; so are
// the lists after checker, hexagon, brick, object and the like, whose entries sit at 0, 1, 2, ...

#include "scene/color.h"

#include <glm/vec2.hpp>

#include <vector>

namespace povtrace {

template <typename T>
struct BlendMapEntry {
    double value = 0.0;
    T item{};
};

// color_map { [V color C] ... }; the old form [A B color C1 color C2] is read as two entries.
struct ColorMap {
    std::vector<BlendMapEntry<Color>> entries;
};

// slope_map { [V <height, slope>] ... }: the height of the bump at V and its slope there.
struct SlopeMap {
    std::vector<BlendMapEntry<glm::dvec2>> entries;
};

}  // namespace povtrace
