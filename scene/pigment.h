#pragma once
// What colour a point is: a plain colour, or a pattern whose value picks from a colour map, a pigment
// map or a list of colours or pigments. A medium's density is a pigment too.

#include "scene/blend_map.h"
#include "scene/boxed.h"
#include "scene/color.h"
#include "scene/pattern.h"

#include <memory>
#include <optional>
#include <variant>

namespace povtrace {

struct Pigment;

// pigment_map { [V PIGMENT_BODY] ... }, or checker pigment { } pigment { } and the like.
struct PigmentMap {
    std::vector<BlendMapEntry<std::shared_ptr<const Pigment>>> entries;
};

// density_map { [V DENSITY_BODY] ... }, or checker density { } density { } and the like.
struct DensityMap {
    std::vector<BlendMapEntry<std::shared_ptr<const Pigment>>> entries;
};

struct Pigment {
    // Plain when the pigment is a colour. POV-Ray's default pigment is plain black.
    Pattern pattern = makePattern(PatternKind::Plain);
    Color color{glm::dvec3(0.0)};  // the plain colour
    Boxed<Color> quickColor;  // boxed: rarely given
    // The pattern's colours. None: the pattern's default map (POV-Ray has one per pattern).
    std::variant<std::monostate, ColorMap, PigmentMap, DensityMap> map;

    bool isPlain() const { return pattern.kind == PatternKind::Plain; }
};

}  // namespace povtrace
