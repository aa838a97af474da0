#pragma once
// The vector function that `function { transform { ... } }` declares (spline functions are in
// scene/spline.h; pattern and pigment functions, which need textures looked up, in
// texture/texture_functions.h).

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

}  // namespace povtrace
