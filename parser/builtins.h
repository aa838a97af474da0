#pragma once
// POV-Ray's built-in float, vector and string functions, and the keywords that stand for constants
// (pi, true, now, x, ...): everything that needs no more of the parser than BuiltinContext gives.
//
// The parser sees a keyword, asks findBuiltin, and then
//   - for a constant (parenthesized == false), calls callBuiltin with no arguments at once;
//   - otherwise expects '(', parses comma-separated arguments up to ')', each as argumentKind(i) says,
//     and calls callBuiltin. callBuiltin checks the count and the kinds itself, so the parser may parse
//     every argument as a general expression.
// Functions that need the parser's own state are not here: defined, dimensions, dimension_size, inside,
// trace, min_extent, max_extent, clock, clock_delta, clock_on, version, the mesh queries, prod and sum
// (only valid inside function { }), and vturbulence (needs the noise generator).
//
// Behaviour follows povray 3.7.0, checked by experiment; builtins.cpp says where it surprised us.

#include "lexer/diagnostic.h"
#include "lexer/keyword.h"
#include "lexer/source.h"
#include "parser/value.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace povtrace {

// How the parser should read an argument. Each is parsed as an expression; callBuiltin checks it.
//   Float:  a float (POV-Ray rejects a vector or colour here);
//   Vector: a float (promoted to <f,f,f>) or a vector of 2 or 3 components (padded with zeros);
//   String: a string expression;
//   Any:    any numeric expression, kept as it is (vstr's vector).
enum class ArgumentKind { Float, Vector, String, Any };

struct BuiltinSignature {
    Keyword keyword = Keyword::None;
    std::vector<ArgumentKind> required;  // the arguments every call has, in order
    std::vector<ArgumentKind> optional;  // may follow the required ones, in order: select's 4th, datetime's
    bool variadic = false;               // the last required kind repeats: min(a, b, c, ...), concat(...)
    bool parenthesized = true;           // false for constants such as pi: the keyword alone is the call

    // Whether a call may have `count` arguments.
    bool acceptsCount(std::size_t count) const;
    // How to parse argument `index` (0-based); for an index past the last, the last kind.
    ArgumentKind argumentKind(std::size_t index) const;
};

// What a few built-ins need from the parser. The defaults suit tests and stand-alone use.
struct BuiltinContext {
    // One generator state per seed() call, in order: seed() returns the index, rand() takes it.
    std::vector<std::uint32_t> randomStreams;
    // Whether file_exists finds `name`. povray 3.7 opens it as a text file, looking in the scene's folder
    // and then the library paths, adding no extension; a folder is not found. The default looks for a
    // regular file at `name` as given.
    std::function<bool(const std::string& name)> fileExists = defaultFileExists;
    // What `now` gives: days, with fraction, since 2000-01-01 00:00 UTC. The default reads the clock.
    std::function<double()> now = defaultNow;
    // Warnings from calls (acos(2), vnormalize(<0,0,0>), ...), in order, for the parser to report.
    std::vector<Diagnostic> warnings;

    static bool defaultFileExists(const std::string& name);
    static double defaultNow();
};

// The signature of a built-in function or constant; nullptr when `keyword` is none.
const BuiltinSignature* findBuiltin(Keyword keyword);

// Evaluates a built-in. Throws SceneError at `where` for a wrong argument count or kind and for the
// errors povray reports (sqrt(-1), rand of an unknown stream, substr out of range, ...).
Value callBuiltin(Keyword keyword, const std::vector<Value>& arguments, SourceLocation where,
                  BuiltinContext& context);

// C's (int) conversion as povray's x86-64 build performs it: truncation toward zero, and INT_MIN for
// NaN and for anything outside int's range. int(), div(), the bitwise functions, rand's and seed's
// arguments and str's widths all go through it; array subscripts in povray do too.
int povrayInt(double value);

}  // namespace povtrace
