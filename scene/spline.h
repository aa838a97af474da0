#pragma once
// The SDL's splines: `spline { linear_spline 0, <1,2> 1, <3,4> ... }`, called as S(t) or
// S(t, cubic_spline), and as vector functions (`function { spline { S } }`).
//
// Behaviour is POV-Ray 3.7's, including its corners: keys are kept sorted, a repeated key replaces
// the earlier value, and outside the first and last key the spline holds the end value (cubic
// splines hold the second and next-to-last). With too few keys a quadratic spline is linear and a
// cubic one gives the average of its two keys. Values have 5 components; a spline's size (2 to 5)
// is the largest of its values', at least 2.

#include "scene/function.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace povtrace {

// cubic_spline is POV-Ray's Catmull-Rom spline; natural_spline the natural cubic spline.
enum class SplineKind { Linear, Quadratic, Cubic, Natural };

class Spline {
public:
    using Value = std::array<double, 5>;
    struct Entry {
        double key = 0.0;
        Value value{};
        Value naturalCoefficient{};  // second derivatives of the natural spline, per component
    };

    SplineKind kind = SplineKind::Linear;
    int size = 2;  // components of the values, 2 to 5

    // Adds or replaces the value at `key`, keeping the keys sorted. Call prepare() after the last.
    void insert(double key, const Value& value);
    // Computes what natural_spline interpolation needs; once all keys are in.
    void prepare();
    const std::vector<Entry>& entries() const { return entries_; }

    // The value at `t`, interpolated as `kind` says (the spline's own kind by default).
    Value evaluate(double t) const { return evaluate(t, kind); }
    Value evaluate(double t, SplineKind as) const;

private:
    // Index of the first key above t: 0 at or before the first key, entries.size() at or after the last.
    std::size_t segmentEnd(double t) const;

    std::vector<Entry> entries_;
};

// A spline as a function of one parameter, for `function { spline { ... } }`.
class SplineFunction final : public VectorFunction {
public:
    explicit SplineFunction(std::shared_ptr<const Spline> spline) : spline_(std::move(spline)) {}
    int parameterCount() const override { return 1; }
    int resultSize() const override { return spline_->size; }
    void evaluate(const double* arguments, double* result, const FunctionContext&) const override {
        const Spline::Value v = spline_->evaluate(arguments[0]);
        for (int i = 0; i < 5; ++i) result[i] = v[std::size_t(i)];
    }
    std::string kindName() const override { return "spline"; }

private:
    std::shared_ptr<const Spline> spline_;
};

}  // namespace povtrace
