#pragma once
// How a surface's normal is perturbed: a pattern, how far it bends the normal, and maps.

#include "scene/blend_map.h"
#include "scene/pattern.h"

#include <memory>
#include <variant>

namespace povtrace {

struct Normal;

// normal_map { [V NORMAL_BODY] ... }, or checker normal { } normal { } and the like.
struct NormalMap {
    std::vector<BlendMapEntry<std::shared_ptr<const Normal>>> entries;
};

struct Normal {
    Pattern pattern;
    double amount = 0.5;     // bump_size, or the float after the pattern
    double accuracy = 0.02;  // POV-Ray's default; patterns with sharp edges also get 0.02
    std::variant<std::monostate, NormalMap, SlopeMap> map;
};

}  // namespace povtrace
