#include "app/render_command.h"

#include "app/render_job.h"
#include "app/render_statistics.h"
#include "image/image_io.h"
#include "lexer/diagnostic.h"
#include "render/renderer.h"

#include <iomanip>
#include <iostream>
#include <optional>

namespace povtrace {

const char* const kUsage = R"(usage: povtrace [switches] [scene.pov] [file.ini ...]
       povtrace compare scene.pov [switches] [--tolerance T] [--max-fraction F]
                        [--sheet FILE] [--reference-cache DIR]
       povtrace compare --images ours.png theirs.png [--tolerance T] [--max-fraction F]

Switches are POV-Ray's: +Iscene.pov +Oout.png +W320 +H240 +A0.3 +AM2 +R3 +J -J +WT4 +Lpath
+FN +FN16 +FT +FP +FE +FH +UA +D -D +V -V +P +K1.0 +SR +ER +SC +EC Declare=Name=Value,
and animation: +KFI1 +KFF10 +KI0 +KF1 +SF3 +EF5 +STP2 +KC (each frame to scene01.png, ...).
With no scene, povtrace renders its built-in showcase scene.
)";

std::optional<Options> readOptions(const std::vector<std::string>& arguments) {
    OptionParser parser;
    parser.readDefaultIni();
    for (const auto& argument : arguments) parser.parseArgument(argument);
    for (const auto& message : parser.messages())
        std::cerr << "povtrace: " << (message.fatal ? "error: " : "warning: ") << message.text << '\n';
    if (parser.hasFatal()) return std::nullopt;
    return parser.options();
}

void reportFailure(const std::exception& error, const SourceManager& sources) {
    if (const auto* sceneError = dynamic_cast<const SceneError*>(&error))
        std::cerr << formatDiagnostic(sceneError->diagnostic(), sources);
    else
        std::cerr << "povtrace: error: " << error.what() << '\n';
}

int runRender(const std::vector<std::string>& arguments) {
    const auto options = readOptions(arguments);
    if (!options) return 1;
    if (options->showVersion) {
        std::cout << "povtrace 0.1 (reads POV-Ray 3.7 scenes)\n";
        return 0;
    }
    if (options->showHelp) {
        std::cout << kUsage;
        return 0;
    }
    // OpenImageIO loads while the scene is read and traced when the picture is to be written. Without
    // an output file (-F) it loads only if the scene reads an image, which saves 0.35 s a run.
    startThreadLibrary();
    std::optional<ImageModulePreload> imageModuleLoading;
    if (options->outputToFile) imageModuleLoading.emplace();
    // Each frame of an animation is parsed afresh, as POV-Ray does; the first failure ends the run.
    const AnimationPlan plan = planAnimation(*options);
    std::optional<DebugStream> debug;
    try {
        debug.emplace(debugFilePath(*options), options->debugConsole);
    } catch (const std::exception& error) {
        std::cerr << "povtrace: error: " << error.what() << '\n';
        return 1;
    }
    for (const AnimationFrame& frame : plan.frames) {
        SourceManager sources;
        try {
            const RenderedPicture picture = renderPicture(*options, frame, *debug, sources, std::cerr);
            if (options->outputToFile) {
                const auto path = frameOutputPath(outputPath(*options), plan, frame);
                writeImage(path, picture.image, picture.write);
                if (options->verbose) std::cerr << "povtrace: wrote " << path.string() << '\n';
            }
            if (options->statistics) printStatistics(std::cerr, picture, options->width, options->height);
            // As POV-Ray's statistics, for tools that compare the two (bench/, the conformance run).
            std::cerr << "povtrace: parse time " << std::fixed << std::setprecision(3) << picture.parseSeconds
                      << " s, trace time " << picture.traceSeconds << " s\n" << std::defaultfloat;
        } catch (const std::exception& error) {
            reportFailure(error, sources);
            return 1;
        }
    }
    return 0;
}

}  // namespace povtrace
