#pragma once
// The image files' module: OpenImageIO and the ~260 shared libraries it brings are loaded only with
// it (dlopen), on another thread while the scene is read, instead of before main() runs: that
// costs about 0.35 s at every start. image_io.cpp and compare.cpp call through this table.

#include "image/compare.h"
#include "image/image_io.h"

namespace povtrace {

struct ImageModule {
    void (*write)(const std::filesystem::path& path, const Image& image, const WriteSettings& settings);
    Image (*read)(const std::filesystem::path& path);
    Comparison (*compare)(const Image& ours, const Image& reference, const ComparisonCriteria& criteria);
    void (*writeSheet)(const std::filesystem::path& path, const Image& ours, const Image& reference);
};

// The loaded module; loads it on the first call (from any thread). Throws std::runtime_error when
// it cannot be loaded.
const ImageModule& imageModule();

}  // namespace povtrace

// The one symbol the module exports.
extern "C" __attribute__((visibility("default"))) const povtrace::ImageModule* povtrace_image_module();
