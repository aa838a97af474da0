#pragma once
// POV-Ray's deterministic anti-aliasing jitter: an offset in [-0.5, 0.5] per axis, looked up from a
// table by hashing the sample's position, so the same scene always jitters the same way.

#include <glm/vec2.hpp>

namespace povtrace {

glm::dvec2 jitter2d(double x, double y);

}  // namespace povtrace
