#pragma once
// Radiosity's pretrace, as POV-Ray 3.7 lays it out: passes over the picture at pixel spacings from
// pretrace_start down to pretrace_end (fractions of the picture's larger side, halving each pass),
// each pass block by block (see render/radiosity.h for how the blocks share their samples).

#include "scene/radiosity.h"

#include <functional>
#include <vector>

namespace povtrace {

// The pixel spacing of each pass.
std::vector<double> pretraceSpacings(const RadiositySettings& settings, int width, int height);

// Calls trace(x, y) at each position of one pass (POV-Ray's pixel coordinates) in the block of
// columns [left, right) and rows [top, bottom).
void forEachPretracePosition(double spacing, int left, int top, int right, int bottom,
                             const std::function<void(double x, double y)>& trace);

}  // namespace povtrace
