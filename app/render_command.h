#pragma once
// `povtrace [switches] [scene.pov] [file.ini]`: what `povray` does with the same arguments.

#include "app/options.h"
#include "lexer/source.h"

#include <optional>
#include <string>
#include <vector>

namespace povtrace {

// What -h and --help print.
extern const char* const kUsage;

// Reads the default INI file and then each argument, printing warnings; nullopt after a fatal problem,
// which has been printed.
std::optional<Options> readOptions(const std::vector<std::string>& arguments);

// Prints a failure of the scene or the render the way a compiler would, for either exception type.
void reportFailure(const std::exception& error, const SourceManager& sources);

// Returns the exit status.
int runRender(const std::vector<std::string>& arguments);

}  // namespace povtrace
