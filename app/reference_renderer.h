#pragma once
// POV-Ray itself, run as the reference: the same scene, the same switches, its picture returned.
// Pictures are cached by what determines them (the scene's text and that of every file it read, the
// switches, POV-Ray's version), so a test suite renders each reference once.

#include <filesystem>
#include <string>
#include <vector>

namespace povtrace {

struct ReferenceRequest {
    std::filesystem::path scene;             // the .pov file
    std::vector<std::string> switches;       // as the user gave them, less +I and +O
    std::vector<std::filesystem::path> inputs;  // every file the scene read, for the cache key
    std::filesystem::path cacheFolder;       // empty: no cache
    // What POV-Ray names its picture when told +Opovray.png: povray03.png for frame 3 of an animation.
    std::filesystem::path pictureName = "povray.png";
};

// Renders with `povray` from the scene's folder (POV-Ray finds includes relative to where it runs) to
// a PNG, and returns its path. Throws std::runtime_error with POV-Ray's own messages when it fails.
std::filesystem::path renderReference(const ReferenceRequest& request, const std::filesystem::path& scratch);

}  // namespace povtrace
