#pragma once
// `function { pattern { ... } }` and `function { pigment { ... } }`: a pattern's value and a pigment's
// colour as functions of x, y, z that user functions call. They are scene/function.h's VectorFunction,
// so the scene model holds them without knowing how textures are looked up; they live here, where it
// is known.

#include "scene/function.h"
#include "scene/pigment.h"

#include <string>

namespace povtrace {

// The pattern's value at (x, y, z), as POV-Ray's pattern functions give it: through its warps, shaped by
// frequency, phase and wave type; no map. One value.
class PatternValueFunction final : public VectorFunction {
public:
    explicit PatternValueFunction(Pattern pattern);
    int parameterCount() const override { return 3; }
    int resultSize() const override { return 1; }
    void evaluate(const double* arguments, double* result, const FunctionContext& context) const override;
    // False while the pattern cannot be looked up yet (texture/pattern_value.h's unevaluatedPart).
    bool supported() const override { return supported_; }
    std::string kindName() const override { return "pattern"; }

private:
    Pattern pattern_;
    bool supported_;
};

// The pigment's colour at (x, y, z): red, green, blue, filter, transmit.
class PigmentColorFunction final : public VectorFunction {
public:
    explicit PigmentColorFunction(Pigment pigment);
    int parameterCount() const override { return 3; }
    int resultSize() const override { return 5; }
    void evaluate(const double* arguments, double* result, const FunctionContext& context) const override;
    bool supported() const override { return supported_; }
    std::string kindName() const override { return "pigment"; }

private:
    Pigment pigment_;
    bool supported_;
};

}  // namespace povtrace
