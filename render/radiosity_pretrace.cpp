#include "render/radiosity_pretrace.h"

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {
constexpr double kEpsilon = 1e-10;
constexpr int kMaxPasses = 100;  // POV-Ray keeps a pass number in a byte
}  // namespace

std::vector<double> pretraceSpacings(const RadiositySettings& settings, int width, int height) {
    const double side = double(std::max(width, height));
    double start = side * settings.pretraceStart;
    const double end = std::max(1.0, side * settings.pretraceEnd);
    start = std::max(start, end);
    int passes = int(std::floor(std::log2(start / end) + (1.0 - kEpsilon))) + 1;
    if (passes > kMaxPasses) {
        passes = kMaxPasses;
        start = end * std::pow(2.0, double(passes));
    }
    std::vector<double> spacings;
    for (int pass = 0; pass < passes; ++pass) spacings.push_back(std::max(start * std::pow(0.5, double(pass)), end));
    return spacings;
}

void forEachPretracePosition(double spacing, int left, int top, int right, int bottom,
                             const std::function<void(double x, double y)>& trace) {
    // A position stands for the square of `spacing` pixels it starts; it is traced at the middle.
    const double offset = (spacing - 1.0) / 2.0;
    const double startX = std::ceil((left - 0.5) / spacing) * spacing;
    const double startY = std::ceil((top - 0.5) / spacing) * spacing;
    for (double y = startY; y < bottom; y += spacing)
        for (double x = startX; x < right; x += spacing) trace(x + offset, y + offset);
}

}  // namespace povtrace
