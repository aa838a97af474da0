#pragma once
// Pixel-by-pixel comparison of two pictures of the same size, as the reference tests and
// `povtrace compare` judge them.

#include "image/image.h"

#include <filesystem>
#include <string>

namespace povtrace {

struct ComparisonCriteria {
    double channelTolerance = 0.02;     // a pixel differs when any channel is off by more than this
    double maxDifferingFraction = 0.005;  // the pictures match when at most this share of pixels differ
};

struct Comparison {
    std::size_t pixels = 0;
    std::size_t differingPixels = 0;
    double maxError = 0.0;
    int maxErrorX = 0, maxErrorY = 0;
    double meanError = 0.0;
    double psnr = 0.0;  // dB; infinite for identical pictures

    double differingFraction() const { return pixels ? double(differingPixels) / double(pixels) : 0.0; }
    bool matches(const ComparisonCriteria& criteria) const {
        return differingFraction() <= criteria.maxDifferingFraction;
    }
};

// Compares two pictures of the same size in their file values; throws std::invalid_argument otherwise.
Comparison compareImages(const Image& ours, const Image& reference, const ComparisonCriteria& criteria);

// "differing 0.12% of pixels (92 of 76800) > 0.02, max error 0.0314 at (10,20), PSNR 48.1 dB"
std::string describe(const Comparison& comparison, const ComparisonCriteria& criteria);

// Writes ours | reference | a heat map of their difference, side by side, to `path`.
void writeComparisonSheet(const std::filesystem::path& path, const Image& ours, const Image& reference);

}  // namespace povtrace
