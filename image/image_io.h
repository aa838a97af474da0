#pragma once
// Every image povtrace reads or writes goes through OpenImageIO, in a module loaded when first
// needed (image_module.h).

#include "image/image.h"

#include <filesystem>
#include <string>
#include <thread>

namespace povtrace {

enum class FileFormat { Png, Tga, CompressedTga, Ppm, Exr, Hdr, Bmp, Jpeg };

// How pixel values become file values: encoded with the file's gamma (sRGB or a power law), or left as
// they are (POV-Ray writes scenes without gamma handling that way, and floating-point files always).
struct Encoding {
    enum class Curve { None, Srgb, Power } curve = Curve::Srgb;
    double gamma = 2.2;  // for Power: file value = value^(1/gamma)
};

struct WriteSettings {
    FileFormat format = FileFormat::Png;
    int bitsPerChannel = 8;  // integer formats only
    bool alpha = false;
    Encoding encoding;
};

double encode(const Encoding& encoding, double linear);

// The file extension POV-Ray gives each format, with its dot.
std::string extensionFor(FileFormat format);

// Writes atomically: a temporary file beside `path` is renamed over it once complete, so a failed
// write never leaves a half-written image. Throws std::runtime_error with OpenImageIO's message.
void writeImage(const std::filesystem::path& path, const Image& image, const WriteSettings& settings);

// Reads any format OpenImageIO knows as RGBA floats, as the file stores them (no gamma decoding).
Image readImage(const std::filesystem::path& path);

// Starts loading the image module on another thread, so that it is there when the picture is
// written; waits for that thread when it goes out of scope (a process must not exit while a library
// is being loaded).
class ImageModulePreload {
public:
    ImageModulePreload();
    ~ImageModulePreload();
    ImageModulePreload(const ImageModulePreload&) = delete;
    ImageModulePreload& operator=(const ImageModulePreload&) = delete;

private:
    std::thread loader_;
};

}  // namespace povtrace
