#include "image/compare.h"

#include "image/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace povtrace {

namespace OIIO = OIIO_NAMESPACE;

namespace {

OIIO::ImageBuf toBuffer(const Image& image) {
    OIIO::ImageBuf buffer(OIIO::ImageSpec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT));
    buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
    return buffer;
}

Image fromBuffer(const OIIO::ImageBuf& buffer) {
    Image image(buffer.spec().width, buffer.spec().height);
    buffer.get_pixels(OIIO::ROI(0, image.width, 0, image.height, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT,
                      image.pixels.data());
    return image;
}

}  // namespace

Comparison compareImages(const Image& ours, const Image& reference, const ComparisonCriteria& criteria) {
    if (ours.width != reference.width || ours.height != reference.height)
        throw std::invalid_argument("cannot compare a " + std::to_string(ours.width) + "x" +
                                    std::to_string(ours.height) + " picture with a " +
                                    std::to_string(reference.width) + "x" + std::to_string(reference.height) + " one");
    const auto result = OIIO::ImageBufAlgo::compare(toBuffer(ours), toBuffer(reference), float(criteria.channelTolerance),
                                                    float(criteria.channelTolerance));
    Comparison comparison;
    comparison.pixels = std::size_t(ours.width) * ours.height;
    comparison.differingPixels = result.nfail;
    comparison.maxError = result.maxerror;
    comparison.maxErrorX = result.maxx;
    comparison.maxErrorY = result.maxy;
    comparison.meanError = result.meanerror;
    comparison.psnr = result.rms_error > 0 ? result.PSNR : std::numeric_limits<double>::infinity();
    return comparison;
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

void writeComparisonSheet(const std::filesystem::path& path, const Image& ours, const Image& reference) {
    namespace Algo = OIIO::ImageBufAlgo;
    const int w = ours.width, h = ours.height;
    OIIO::ImageBuf a = toBuffer(ours), b = toBuffer(reference);
    // The difference, largest channel, scaled so that the tolerance (0.02) already shows clearly.
    OIIO::ImageBuf difference = Algo::absdiff(a, b);
    OIIO::ImageBuf largest = Algo::maxchan(difference);
    OIIO::ImageBuf scaled = Algo::mul(largest, 10.0f);
    OIIO::ImageBuf heat = Algo::color_map(Algo::clamp(scaled, 0.0f, 1.0f), 0, "inferno");

    OIIO::ImageBuf sheet(OIIO::ImageSpec(3 * w, h, 4, OIIO::TypeDesc::FLOAT));
    Algo::fill(sheet, {0.0f, 0.0f, 0.0f, 1.0f});
    Algo::paste(sheet, 0, 0, 0, 0, a);
    Algo::paste(sheet, w, 0, 0, 0, b);
    Algo::paste(sheet, 2 * w, 0, 0, 0, heat, OIIO::ROI(0, w, 0, h, 0, 1, 0, 3));
    Image combined = fromBuffer(sheet);
    for (auto& p : combined.pixels) p.a = 1.0f;
    WriteSettings settings;
    settings.encoding.curve = Encoding::Curve::None;  // the pictures are file values already
    writeImage(path, combined, settings);
}

}  // namespace povtrace
