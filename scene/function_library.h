#pragma once
// POV-Ray's built-in function library, by the numbers that functions.inc gives it:
// `#declare f_torus = function { internal(70) }`. Each takes x, y, z and then its own parameters;
// the formulas are POV-Ray 3.7's (its fnintern.cpp), written anew.

#include "scene/function.h"

#include <vector>

namespace povtrace {

struct InternalFunction {
    const char* name;    // functions.inc's name, for messages
    int parameterCount;  // x, y, z included
    // Takes parameterCount values, which it may overwrite.
    double (*evaluate)(double* arguments, const FunctionContext& context);
    bool supported = true;  // false: gives 0 (f_pattern, whose pattern is not evaluated here)
};

// Indexed by internal(N)'s N.
const std::vector<InternalFunction>& internalFunctions();

}  // namespace povtrace
