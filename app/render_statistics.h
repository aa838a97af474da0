#pragma once
// POV-Ray-style statistics after a render: pixels and rays, ray-shape tests by shape, shadow rays,
// the kd-tree and the times of each phase.

#include "app/render_job.h"

#include <iosfwd>

namespace povtrace {

void printStatistics(std::ostream& out, const RenderedPicture& picture, int width, int height);

}  // namespace povtrace
