#include "app/render_command.h"

#include "app/render_job.h"
#include "lexer/diagnostic.h"

#include <iostream>

namespace povtrace {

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
    SourceManager sources;
    try {
        const RenderedPicture picture = renderPicture(*options, sources, std::cerr);
        if (options->outputToFile) {
            const auto path = outputPath(*options);
            writeImage(path, picture.image, picture.write);
            if (options->verbose) std::cerr << "povtrace: wrote " << path.string() << '\n';
        }
    } catch (const std::exception& error) {
        reportFailure(error, sources);
        return 1;
    }
    return 0;
}

}  // namespace povtrace
