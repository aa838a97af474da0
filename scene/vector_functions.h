#pragma once
// The vector functions that `function { transform { ... } }`, `function { pigment { ... } }` and
// `function { pattern { ... } }` declare (spline functions are in scene/spline.h).

#include "scene/function.h"
#include "scene/transform.h"

#include <string>

namespace povtrace {

// A transformation as a function of x, y, z: the transformed point.
class TransformFunction final : public VectorFunction {
public:
    explicit TransformFunction(Transform transform) : transform_(transform) {}
    int parameterCount() const override { return 3; }
    int resultSize() const override { return 3; }
    void evaluate(const double* arguments, double* result, const FunctionContext&) const override {
        const glm::dvec3 p = transform_.point({arguments[0], arguments[1], arguments[2]});
        result[0] = p.x, result[1] = p.y, result[2] = p.z;
    }
    std::string kindName() const override { return "transform"; }
    const Transform& transform() const { return transform_; }

private:
    Transform transform_;
};

// A function of x, y, z whose values come from a pigment or pattern that is not evaluated here yet:
// it is kept, gives zeros, and says it is not supported.
class UnsupportedVectorFunction final : public VectorFunction {
public:
    UnsupportedVectorFunction(std::string kind, int parameterCount, int resultSize)
        : kind_(std::move(kind)), parameterCount_(parameterCount), resultSize_(resultSize) {}
    int parameterCount() const override { return parameterCount_; }
    int resultSize() const override { return resultSize_; }
    void evaluate(const double*, double* result, const FunctionContext&) const override {
        for (int i = 0; i < resultSize_; ++i) result[i] = 0.0;
    }
    bool supported() const override { return false; }
    std::string kindName() const override { return kind_; }

private:
    std::string kind_;
    int parameterCount_;
    int resultSize_;
};

}  // namespace povtrace
