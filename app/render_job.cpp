#include "app/render_job.h"

#include "app/default_scene.h"
#include "app/progress_line.h"
#include "lexer/diagnostic.h"
#include "parser/parser.h"
#include "render/gamma.h"
#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <ostream>
#include <stdexcept>

#include <unistd.h>

#ifndef POVTRACE_INCLUDE_DIR
#define POVTRACE_INCLUDE_DIR "/usr/share/povray-3.7/include"
#endif

namespace povtrace {

namespace {

FileFormat formatFor(char letter) {
    switch (letter) {
    case 'T': return FileFormat::Tga;
    case 'C': return FileFormat::CompressedTga;
    case 'P': return FileFormat::Ppm;
    case 'E': return FileFormat::Exr;
    case 'H': return FileFormat::Hdr;
    case 'B': return FileFormat::Bmp;
    case 'J': return FileFormat::Jpeg;
    default: return FileFormat::Png;
    }
}

ParseOptions parseOptionsFor(const Options& options, const AnimationFrame& frame, DebugStream& debug) {
    ParseOptions parse;
    parse.libraryPaths = options.libraryPaths;
    parse.libraryPaths.emplace_back(POVTRACE_INCLUDE_DIR);
    parse.frame = frame;
    parse.inputFileName = options.inputFile.string();
    parse.imageWidth = options.width;
    parse.imageHeight = options.height;
    for (const auto& declaration : options.declarations)
        parse.declarations.emplace_back(declaration.name, declaration.isString ? Value(declaration.text)
                                                                               : Value(declaration.number));
    parse.debugOutput = [&debug](const std::string& text) { debug.print(text); };
    return parse;
}

RenderSettings renderSettingsFor(const Options& options) {
    RenderSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    std::string regionError;
    const auto region = renderRegion(options, &regionError);
    if (!region) throw std::runtime_error(regionError);
    settings.region = {region->left, region->right, region->top, region->bottom};
    settings.antialias.enabled = options.antialias;
    settings.antialias.method = options.samplingMethod;
    // As POV-Ray: a jitter amount is clipped to [0, 1], and -J means none.
    settings.antialias.jitterAmount = options.jitter ? std::clamp(options.jitterAmount, 0.0, 1.0) : 0.0;
    settings.antialias.threshold = std::clamp(options.antialiasThreshold, 0.0, 1.0);
    settings.antialias.depth = std::clamp(options.antialiasDepth, 1, 9);
    settings.antialias.gamma = options.antialiasGamma.value_or(2.5);
    settings.threads = options.threads;
    settings.outputAlpha = options.outputAlpha;
    return settings;
}

}  // namespace

std::filesystem::path resolveSceneFile(const Options& options) {
    std::filesystem::path scene = options.inputFile;
    std::error_code ignored;
    if (!std::filesystem::exists(scene, ignored) && scene.extension().empty()) scene += ".pov";
    return scene;
}

WriteSettings writeSettingsFor(const Options& options) {
    WriteSettings write;
    write.format = formatFor(options.outputFormat);
    write.bitsPerChannel = options.bitDepth;
    write.alpha = options.outputAlpha;
    return write;
}

std::filesystem::path outputPath(const Options& options) {
    if (options.inputFile.empty() && options.outputFile.empty())
        return "showcase" + extensionFor(formatFor(options.outputFormat));
    return defaultOutputFile(options);
}

std::filesystem::path debugFilePath(const Options& options) {
    if (options.debugFile.empty() || options.debugFile.is_absolute() || !options.outputToFile)
        return options.debugFile;
    return outputPath(options).parent_path() / options.debugFile;
}

RenderedPicture renderPicture(const Options& options, const AnimationFrame& frame, DebugStream& debug,
                              SourceManager& sources, std::ostream& log) {
    FileId file;
    if (options.inputFile.empty()) {
        file = sources.add("showcase.pov", std::string(kDefaultScene));
    } else {
        const auto scenePath = resolveSceneFile(options);
        const auto loaded = sources.load(scenePath);
        if (!loaded) throw std::runtime_error("cannot open scene file '" + options.inputFile.string() + "'");
        file = *loaded;
    }
    using Clock = std::chrono::steady_clock;
    const auto parseStart = Clock::now();
    ParseResult parsed = parseScene(sources, file, parseOptionsFor(options, frame, debug));
    const auto traceStart = Clock::now();
    for (const Diagnostic& warning : parsed.warnings) log << formatDiagnostic(warning, sources);

    RenderedPicture picture;
    RenderSettings settings = renderSettingsFor(options);
    ProgressLine progress(options.progress && isatty(STDERR_FILENO));
    if (progress.shown()) settings.progress = [&progress](std::size_t done, std::size_t all) { progress.update(done, all); };
    picture.image = render(parsed.scene, settings, &picture.report);
    progress.finish();
    picture.parseSeconds = std::chrono::duration<double>(traceStart - parseStart).count();
    picture.traceSeconds = std::chrono::duration<double>(Clock::now() - traceStart).count();
    picture.write = writeSettingsFor(options);
    picture.write.encoding = fileEncoding(gammaPolicy(parsed.scene), options.fileGamma);
    return picture;
}

}  // namespace povtrace
