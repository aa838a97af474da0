#include "app/compare_command.h"

#include "app/reference_renderer.h"
#include "app/render_command.h"
#include "app/render_job.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "render/renderer.h"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <strings.h>

namespace povtrace {

namespace {

struct CompareFlags {
    ComparisonCriteria criteria;
    std::filesystem::path sheet;           // empty: <scene>.compare.png in the current folder
    std::filesystem::path referenceCache;  // empty: render the reference every time
};

bool startsWithNoCase(const std::string& text, const char* prefix) {
    return strncasecmp(text.c_str(), prefix, std::strlen(prefix)) == 0;
}

// What POV-Ray should be given of the user's arguments: everything but the scene and output names
// (we pass our own), with INI files made absolute because POV-Ray runs from the scene's folder.
std::vector<std::string> switchesForPovray(const std::vector<std::string>& arguments) {
    std::vector<std::string> kept;
    for (const auto& argument : arguments) {
        const bool isSwitch = !argument.empty() && (argument[0] == '+' || argument[0] == '-');
        if (isSwitch) {
            if (argument.size() > 1 && (std::toupper(argument[1]) == 'I' || std::toupper(argument[1]) == 'O')) continue;
            kept.push_back(argument);
        } else if (argument.find('=') != std::string::npos) {
            if (startsWithNoCase(argument, "Input_File_Name") || startsWithNoCase(argument, "Output_File_Name")) continue;
            kept.push_back(argument);
        } else {
            const auto bracket = argument.find('[');
            const std::string file = argument.substr(0, bracket);
            if (file.size() > 4 && strcasecmp(file.c_str() + file.size() - 4, ".ini") == 0)
                kept.push_back(std::filesystem::absolute(file).string() +
                               (bracket == std::string::npos ? "" : argument.substr(bracket)));
            // Anything else is the scene file, which we name ourselves.
        }
    }
    return kept;
}

// Splits our own --flags from POV-Ray's switches; returns false (after a message) on a bad flag.
bool splitFlags(const std::vector<std::string>& arguments, CompareFlags& flags, std::vector<std::string>& rest) {
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (argument.rfind("--", 0) != 0) {
            rest.push_back(argument);
            continue;
        }
        if (i + 1 >= arguments.size()) {
            std::cerr << "povtrace compare: error: " << argument << " needs a value\n";
            return false;
        }
        const std::string& value = arguments[++i];
        char* end = nullptr;
        if (argument == "--tolerance") flags.criteria.channelTolerance = std::strtod(value.c_str(), &end);
        else if (argument == "--max-fraction") flags.criteria.maxDifferingFraction = std::strtod(value.c_str(), &end);
        else if (argument == "--sheet") flags.sheet = value;
        else if (argument == "--reference-cache") flags.referenceCache = value;
        else {
            std::cerr << "povtrace compare: error: unknown option " << argument << '\n';
            return false;
        }
        if (end && *end) {
            std::cerr << "povtrace compare: error: " << argument << " needs a number, not '" << value << "'\n";
            return false;
        }
    }
    return true;
}

}  // namespace

// povtrace compare --images OURS THEIRS [--tolerance T] [--max-fraction F]: two pictures already
// made (bench/ renders both programs itself and compares what they wrote).
int compareFiles(const std::vector<std::string>& files, const CompareFlags& flags) {
    if (files.size() != 2) {
        std::cerr << "povtrace compare: error: --images needs two picture files\n";
        return 2;
    }
    try {
        const Comparison comparison = compareImages(readImage(files[0]), readImage(files[1]), flags.criteria);
        const bool match = comparison.matches(flags.criteria);
        std::cout << files[0] << ": " << (match ? "match" : "DIFFERENT") << ": " << describe(comparison, flags.criteria) << '\n';
        return match ? 0 : 1;
    } catch (const std::exception& error) {
        std::cerr << "povtrace compare: error: " << error.what() << '\n';
        return 2;
    }
}

int runCompare(const std::vector<std::string>& arguments) {
    startThreadLibrary();
    const ImageModulePreload imageModuleLoading;  // while POV-Ray and povtrace render
    CompareFlags flags;
    std::vector<std::string> switches;
    if (!arguments.empty() && arguments[0] == "--images") {
        if (!splitFlags({arguments.begin() + 1, arguments.end()}, flags, switches)) return 2;
        return compareFiles(switches, flags);
    }
    if (!splitFlags(arguments, flags, switches)) return 2;
    const auto options = readOptions(switches);
    if (!options) return 2;
    if (options->inputFile.empty()) {
        std::cerr << "povtrace compare: error: no scene file given\n";
        return 2;
    }

    char scratchTemplate[] = "/tmp/povtrace-compare-XXXXXX";
    if (!mkdtemp(scratchTemplate)) {
        std::cerr << "povtrace compare: error: cannot make a scratch folder in /tmp\n";
        return 2;
    }
    const std::filesystem::path scratch = scratchTemplate;
    struct RemoveScratch {
        std::filesystem::path path;
        ~RemoveScratch() {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    } removeScratch{scratch};

    // Of an animation, the first frame asked for is compared.
    const AnimationPlan plan = planAnimation(*options);
    const AnimationFrame& frame = plan.frames.front();
    SourceManager sources;
    Image ours, reference;
    try {
        DebugStream debug({}, options->debugConsole);  // compare writes no debug file
        RenderedPicture picture = renderPicture(*options, frame, debug, sources, std::cerr);
        // Both pictures are compared as 8-bit PNG file values, whatever the switches asked for.
        picture.write.format = FileFormat::Png;
        writeImage(scratch / "povtrace.png", picture.image, picture.write);
        ours = readImage(scratch / "povtrace.png");
    } catch (const std::exception& error) {
        std::cerr << "povtrace compare: povtrace could not render the scene:\n";
        reportFailure(error, sources);
        return 2;
    }
    try {
        ReferenceRequest request;
        request.scene = resolveSceneFile(*options);
        request.switches = switchesForPovray(switches);
        if (plan.animated) {
            request.switches.push_back("+SF" + std::to_string(frame.frameNumber));
            request.switches.push_back("+EF" + std::to_string(frame.frameNumber));
        }
        request.pictureName = frameOutputPath("povray.png", plan, frame);
        for (std::size_t i = 0; i < sources.fileCount(); ++i) request.inputs.push_back(sources.file(FileId(i)).name);
        request.cacheFolder = flags.referenceCache;
        reference = readImage(renderReference(request, scratch));
    } catch (const std::exception& error) {
        std::cerr << "povtrace compare: " << error.what() << '\n';
        return 2;
    }

    const auto sheet = flags.sheet.empty() ? std::filesystem::path(resolveSceneFile(*options).stem().string() + ".compare.png")
                                           : flags.sheet;
    try {
        const Comparison comparison = compareImages(ours, reference, flags.criteria);
        writeComparisonSheet(sheet, ours, reference);
        const bool match = comparison.matches(flags.criteria);
        std::cout << resolveSceneFile(*options).string() << ": " << (match ? "match" : "DIFFERENT") << ": "
                  << describe(comparison, flags.criteria) << "\n  povtrace | POV-Ray | difference x10: "
                  << sheet.string() << '\n';
        return match ? 0 : 1;
    } catch (const std::exception& error) {
        std::cerr << "povtrace compare: error: " << error.what() << '\n';
        return 2;
    }
}

}  // namespace povtrace
