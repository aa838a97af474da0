#include "image/image_io.h"

#include "image/image_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace povtrace {

namespace {

// Beside the executable first (build/povtrace and build/povtrace_image_oiio.so), then where the
// build put it (for the test programs in other folders).
std::vector<std::string> moduleCandidates() {
    std::vector<std::string> paths;
    std::error_code error;
    const auto executable = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) paths.push_back((executable.parent_path() / "povtrace_image_oiio.so").string());
    paths.push_back(POVTRACE_IMAGE_MODULE);
    return paths;
}

const ImageModule* loadModule() {
    std::string errors;
    for (const std::string& path : moduleCandidates()) {
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            errors += "\n  ";
            errors += dlerror();
            continue;
        }
        using Entry = const ImageModule* (*)();
        if (auto entry = reinterpret_cast<Entry>(dlsym(handle, "povtrace_image_module"))) return entry();
        errors += "\n  " + path + ": no povtrace_image_module";
    }
    throw std::runtime_error("cannot load the image module (povtrace_image_oiio.so):" + errors);
}

}  // namespace

const ImageModule& imageModule() {
    // Initialised once whichever thread comes first; one that fails leaves the next call to try again.
    static const ImageModule* module = loadModule();
    return *module;
}

ImageModulePreload::ImageModulePreload()
    : loader_([] {
          try {
              imageModule();
          } catch (const std::exception&) {
              // Reported where the module is first needed.
          }
      }) {}

ImageModulePreload::~ImageModulePreload() { loader_.join(); }

void writeImage(const std::filesystem::path& path, const Image& image, const WriteSettings& settings) {
    imageModule().write(path, image, settings);
}

Image readImage(const std::filesystem::path& path) { return imageModule().read(path); }

}  // namespace povtrace
