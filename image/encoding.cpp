#include "image/image_io.h"

#include <cmath>

namespace povtrace {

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

}  // namespace povtrace
