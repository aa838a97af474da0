#pragma once
// One render as the command line describes it: read and parse the scene, trace it, and say how the
// picture is to be written. Shared by `povtrace` itself and by `povtrace compare`.

#include "app/animation.h"
#include "app/debug_stream.h"
#include "app/options.h"
#include "image/image_io.h"
#include "lexer/source.h"
#include "render/renderer.h"

#include <filesystem>
#include <iosfwd>

namespace povtrace {

struct RenderedPicture {
    Image image;
    WriteSettings write;
    double parseSeconds = 0;  // wall time of parsing, and of tracing
    double traceSeconds = 0;
    RenderReport report;  // what the renderer counted
};

// The scene file the options name, with POV-Ray's implied ".pov" when the name as given does not exist.
std::filesystem::path resolveSceneFile(const Options& options);

// Throws SceneError for errors in the scene (with `sources` holding the text to quote) and
// std::runtime_error for anything else. Parse warnings go to `log`.
RenderedPicture renderPicture(const Options& options, const AnimationFrame& frame, DebugStream& debug,
                              SourceManager& sources, std::ostream& log);

// Where +GD's file goes: a relative name is beside the output picture (or in the current folder when
// no picture is written), as POV-Ray places it.
std::filesystem::path debugFilePath(const Options& options);

// Where the picture goes: +O, or the scene's name with the format's extension.
std::filesystem::path outputPath(const Options& options);

WriteSettings writeSettingsFor(const Options& options);

}  // namespace povtrace
