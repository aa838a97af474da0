#pragma once
// One render as the command line describes it: read and parse the scene, trace it, and say how the
// picture is to be written. Shared by `povtrace` itself and by `povtrace compare`.

#include "app/animation.h"
#include "app/options.h"
#include "image/image_io.h"
#include "lexer/source.h"

#include <filesystem>
#include <iosfwd>

namespace povtrace {

struct RenderedPicture {
    Image image;
    WriteSettings write;
};

// The scene file the options name, with POV-Ray's implied ".pov" when the name as given does not exist.
std::filesystem::path resolveSceneFile(const Options& options);

// Throws SceneError for errors in the scene (with `sources` holding the text to quote) and
// std::runtime_error for anything else. Parse warnings go to `log`.
RenderedPicture renderPicture(const Options& options, const AnimationFrame& frame, SourceManager& sources,
                              std::ostream& log);

// Where the picture goes: +O, or the scene's name with the format's extension.
std::filesystem::path outputPath(const Options& options);

WriteSettings writeSettingsFor(const Options& options);

}  // namespace povtrace
