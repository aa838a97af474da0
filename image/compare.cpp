#include "image/compare.h"

#include "image/image_module.h"

#include <cstdio>

namespace povtrace {

Comparison compareImages(const Image& ours, const Image& reference, const ComparisonCriteria& criteria) {
    return imageModule().compare(ours, reference, criteria);
}

void writeComparisonSheet(const std::filesystem::path& path, const Image& ours, const Image& reference) {
    imageModule().writeSheet(path, ours, reference);
}

std::string describe(const Comparison& c, const ComparisonCriteria& criteria) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "%.3f%% of pixels differ by more than %g (%zu of %zu; at most %.2f%% allowed), "
                  "max error %.4f at (%d,%d), PSNR %.1f dB",
                  100.0 * c.differingFraction(), criteria.channelTolerance, c.differingPixels, c.pixels,
                  100.0 * criteria.maxDifferingFraction, c.maxError, c.maxErrorX, c.maxErrorY, c.psnr);
    return text;
}

}  // namespace povtrace
