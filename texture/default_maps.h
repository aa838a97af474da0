#pragma once
// The colour map a pigment pattern has when the scene gives none, and the colours of checker, hexagon,
// brick and the other lists where the scene gives fewer than the pattern takes: POV-Ray 3.7's own.

#include "scene/blend_map.h"
#include "scene/pattern.h"

namespace povtrace {

const ColorMap& defaultColorMap(const Pattern& pattern);

}  // namespace povtrace
