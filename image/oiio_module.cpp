// The image module (see image_module.h): every image read, written or compared, through OpenImageIO.

#include "image/image_module.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace povtrace {

namespace OIIO = OIIO_NAMESPACE;

namespace {

bool isFloatFormat(FileFormat format) { return format == FileFormat::Exr || format == FileFormat::Hdr; }

const char* oiioFormatName(FileFormat format) {
    switch (format) {
    case FileFormat::Png: return "png";
    case FileFormat::Tga:
    case FileFormat::CompressedTga: return "targa";
    case FileFormat::Ppm: return "pnm";
    case FileFormat::Exr: return "openexr";
    case FileFormat::Hdr: return "hdr";
    case FileFormat::Bmp: return "bmp";
    case FileFormat::Jpeg: return "jpeg";
    }
    return "png";
}

}  // namespace

void writeWithOiio(const std::filesystem::path& path, const Image& image, const WriteSettings& settings) {
    const bool floating = isFloatFormat(settings.format);
    const bool alpha = settings.alpha && settings.format != FileFormat::Ppm && settings.format != FileFormat::Hdr &&
                       settings.format != FileFormat::Jpeg;
    const int channels = alpha ? 4 : 3;
    const int bits = std::clamp(settings.bitsPerChannel, 1, 16);
    const double maxValue = double((1u << bits) - 1);

    // Integer files get encoded values quantised to the file's bit depth, rounding to nearest as
    // POV-Ray does; float files keep the linear values.
    std::vector<float> data(std::size_t(image.width) * image.height * channels);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const glm::vec4& p = image.pixels[i];
        for (int c = 0; c < 3; ++c) {
            // Pictures hold colour multiplied by alpha; files get it divided out again, as POV-Ray
            // writes them (and black where nothing is opaque).
            double v = p[c];
            if (alpha) v = p.a > 0.0f ? v / p.a : 0.0;
            if (!floating) {
                v = std::clamp(encode(settings.encoding, std::clamp(v, 0.0, 1.0)), 0.0, 1.0);
                v = std::floor(v * maxValue + 0.5) / maxValue;
            }
            data[i * channels + c] = float(v);
        }
        if (alpha) data[i * channels + 3] = std::clamp(p.a, 0.0f, 1.0f);
    }

    OIIO::TypeDesc fileType = floating ? OIIO::TypeDesc::FLOAT : (bits > 8 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    if (settings.format == FileFormat::Exr) fileType = OIIO::TypeDesc::HALF;
    OIIO::ImageSpec spec(image.width, image.height, channels, fileType);
    if (alpha) {
        spec.alpha_channel = 3;
        spec.attribute("oiio:UnassociatedAlpha", 1);  // the values above are divided by alpha already
    }
    if (!floating && bits != 8 && bits != 16) spec.attribute("oiio:BitsPerSample", bits);
    if (settings.format == FileFormat::CompressedTga) spec.attribute("compression", "rle");
    else if (settings.format == FileFormat::Tga) spec.attribute("compression", "none");

    auto out = OIIO::ImageOutput::create(oiioFormatName(settings.format));
    if (!out) throw std::runtime_error("cannot write " + path.string() + ": " + OIIO::geterror());
    // Built by appending: GCC 12 warns falsely (-Wrestrict) about the same expression written with '+'.
    std::string hidden = ".";
    hidden += path.filename().string();
    hidden += ".partial";
    hidden += std::to_string(getpid());
    const auto temporary = path.parent_path() / hidden;
    const std::string tmpName = temporary.string();
    bool ok = out->open(tmpName, spec) && out->write_image(OIIO::TypeDesc::FLOAT, data.data()) && out->close();
    if (!ok) {
        const std::string message = out->geterror();
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw std::runtime_error("cannot write " + path.string() + ": " + message);
    }
    std::error_code renameError;
    std::filesystem::rename(temporary, path, renameError);
    if (renameError) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw std::runtime_error("cannot write " + path.string() + ": " + renameError.message());
    }
}

Image readWithOiio(const std::filesystem::path& path) {
    OIIO::ImageBuf buffer(path.string());
    if (!buffer.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw std::runtime_error("cannot read " + path.string() + ": " + buffer.geterror());
    const OIIO::ImageSpec& spec = buffer.spec();
    Image image(spec.width, spec.height);
    std::vector<float> data(std::size_t(spec.width) * spec.height * spec.nchannels);
    buffer.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, data.data());
    const int n = spec.nchannels;
    image.fileChannels = n;
    const OIIO::ImageSpec& file = buffer.nativespec();  // spec() describes the floats in memory
    const bool integer = file.format.basetype == OIIO::TypeDesc::UINT8 || file.format.basetype == OIIO::TypeDesc::UINT16;
    image.fileBits = integer ? file.get_int_attribute("oiio:BitsPerSample", int(file.format.size()) * 8) : 0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const float* p = &data[i * n];
        glm::vec4 value(0, 0, 0, 1);
        if (n == 1 || n == 2) value = glm::vec4(p[0], p[0], p[0], n == 2 ? p[1] : 1.0f);
        else value = glm::vec4(p[0], p[1], p[2], n >= 4 ? p[3] : 1.0f);
        image.pixels[i] = value;
    }
    return image;
}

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

Comparison compareWithOiio(const Image& ours, const Image& reference, const ComparisonCriteria& criteria) {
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

void writeSheetWithOiio(const std::filesystem::path& path, const Image& ours, const Image& reference) {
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
    writeWithOiio(path, combined, settings);
}

}  // namespace povtrace

extern "C" __attribute__((visibility("default"))) const povtrace::ImageModule* povtrace_image_module() {
    static const povtrace::ImageModule module{povtrace::writeWithOiio, povtrace::readWithOiio,
                                              povtrace::compareWithOiio, povtrace::writeSheetWithOiio};
    return &module;
}
