#pragma once
// Radiosity's pretrace, as POV-Ray 3.7 lays it out: passes over the picture at pixel spacings from
// pretrace_start down to pretrace_end (fractions of the picture's larger side, halving each pass),
// each pass block by block. Here one thread traces them all, in a fixed order, so that the samples
// they leave in the cache do not depend on timing.

#include "scene/radiosity.h"

#include <functional>
#include <vector>

namespace povtrace {

// The pixel spacing of each pass.
std::vector<double> pretraceSpacings(const RadiositySettings& settings, int width, int height);

// Calls trace(x, y) at each pretrace position (POV-Ray's pixel coordinates), pass after pass, in the
// blocks of `blockSize` pixels that cover columns [left, right) and rows [top, bottom).
void forEachPretracePosition(const RadiositySettings& settings, int width, int height, int left, int top, int right,
                             int bottom, int blockSize, const std::function<void(double x, double y)>& trace);

}  // namespace povtrace
