#include "texture/texture_functions.h"

#include "texture/pattern_value.h"
#include "texture/pigment_color.h"

namespace povtrace {

namespace {

LookupSettings settingsFor(const FunctionContext& context) {
    LookupSettings settings;
    settings.noiseGenerator = context.noiseGenerator;
    return settings;
}

}  // namespace

PatternValueFunction::PatternValueFunction(Pattern pattern)
    : pattern_(std::move(pattern)), supported_(canEvaluate(pattern_)) {}

void PatternValueFunction::evaluate(const double* arguments, double* result, const FunctionContext& context) const {
    const glm::dvec3 point(arguments[0], arguments[1], arguments[2]);
    result[0] = patternValue(pattern_, patternPoint(pattern_, point), settingsFor(context));
}

PigmentColorFunction::PigmentColorFunction(Pigment pigment)
    : pigment_(std::move(pigment)), supported_(unevaluatedPart(pigment_).empty()) {}

void PigmentColorFunction::evaluate(const double* arguments, double* result, const FunctionContext& context) const {
    const Color c = pigmentColor(pigment_, supported_, glm::dvec3(arguments[0], arguments[1], arguments[2]), settingsFor(context));
    result[0] = c.rgb.r;
    result[1] = c.rgb.g;
    result[2] = c.rgb.b;
    result[3] = c.filter;
    result[4] = c.transmit;
}

}  // namespace povtrace
