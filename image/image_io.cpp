#include "image/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace povtrace {

namespace OIIO = OIIO_NAMESPACE;

double encode(const Encoding& encoding, double linear) {
    switch (encoding.curve) {
    case Encoding::Curve::None: return linear;
    case Encoding::Curve::Power: return linear > 0 ? std::pow(linear, 1.0 / encoding.gamma) : 0.0;
    case Encoding::Curve::Srgb:
        if (linear <= 0.0031308) return 12.92 * linear;
        return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    }
    return linear;
}

std::string extensionFor(FileFormat format) {
    switch (format) {
    case FileFormat::Png: return ".png";
    case FileFormat::Tga:
    case FileFormat::CompressedTga: return ".tga";
    case FileFormat::Ppm: return ".ppm";
    case FileFormat::Exr: return ".exr";
    case FileFormat::Hdr: return ".hdr";
    case FileFormat::Bmp: return ".bmp";
    case FileFormat::Jpeg: return ".jpg";
    }
    return ".png";
}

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

void writeImage(const std::filesystem::path& path, const Image& image, const WriteSettings& settings) {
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

Image readImage(const std::filesystem::path& path) {
    OIIO::ImageBuf buffer(path.string());
    if (!buffer.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw std::runtime_error("cannot read " + path.string() + ": " + buffer.geterror());
    const OIIO::ImageSpec& spec = buffer.spec();
    Image image(spec.width, spec.height);
    std::vector<float> data(std::size_t(spec.width) * spec.height * spec.nchannels);
    buffer.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, data.data());
    const int n = spec.nchannels;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const float* p = &data[i * n];
        glm::vec4 value(0, 0, 0, 1);
        if (n == 1 || n == 2) value = glm::vec4(p[0], p[0], p[0], n == 2 ? p[1] : 1.0f);
        else value = glm::vec4(p[0], p[1], p[2], n >= 4 ? p[3] : 1.0f);
        image.pixels[i] = value;
    }
    return image;
}

}  // namespace povtrace
