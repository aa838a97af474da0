#pragma once
// Errors and warnings in POV-Ray scene files, printed the way compilers print them:
//   scene.pov:3:12: error: expected '}' but found 'sphere'
//     sphere { <0,0,0> 1
//              ^
//   included from main.pov:1:1

#include "lexer/source.h"

#include <stdexcept>
#include <string>

namespace povtrace {

enum class Severity { Warning, Error };

struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLocation location;
    std::string message;
};

// The full text of a diagnostic: header line, source line, caret, include chain. Ends with a newline.
std::string formatDiagnostic(const Diagnostic& diagnostic, const SourceManager& sources);

// Thrown by the lexer and parser for any error in scene text; the front end catches it, prints it and exits.
class SceneError : public std::runtime_error {
public:
    SceneError(SourceLocation location, std::string message)
        : std::runtime_error(message), location_(location) {}

    SourceLocation location() const { return location_; }
    Diagnostic diagnostic() const { return {Severity::Error, location_, what()}; }

private:
    SourceLocation location_;
};

}  // namespace povtrace
