// The compiled function machine (scene/function.h), built by hand as the parser's compiler builds it.

#include "scene/function.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

// x*x + y*y + z*z - 1, the unit sphere's field.
std::shared_ptr<const Function> sphereField() {
    Function::Builder b({"x", "y", "z"});
    for (int i = 0; i < 3; ++i) {
        b.emit(FunctionOp::Parameter, i);
        b.emit(FunctionOp::Square);
        if (i > 0) b.emit(FunctionOp::Add);
    }
    b.emit(FunctionOp::AddConstant, 0, 0, -1.0);
    return b.finish();
}

TEST(Function, EvaluatesStraightLineCode) {
    const auto f = sphereField();
    EXPECT_EQ(f->parameterCount(), 3);
    EXPECT_DOUBLE_EQ((*f)(1, 2, 3), 13.0);
    EXPECT_DOUBLE_EQ((*f)(0, 0, 0), -1.0);
}

TEST(Function, BranchesAsSelectDoes) {
    // select(x, 10, 20, 30)
    Function::Builder b({"x", "y", "z"});
    b.emit(FunctionOp::Parameter, 0);
    const int branch = b.emit(FunctionOp::Branch);
    const int depth = b.depth();
    b.emit(FunctionOp::Constant, 0, 0, 10);
    const int skip1 = b.emit(FunctionOp::Jump);
    b.setDepth(depth);
    const int equal = b.emit(FunctionOp::Constant, 0, 0, 20);
    const int skip2 = b.emit(FunctionOp::Jump);
    b.setDepth(depth);
    const int greater = b.emit(FunctionOp::Constant, 0, 0, 30);
    b.patch(branch, equal, greater);
    b.patch(skip1, b.here());
    b.patch(skip2, b.here());
    const auto f = b.finish();
    EXPECT_EQ((*f)(-1, 0, 0), 10);
    EXPECT_EQ((*f)(0, 0, 0), 20);
    EXPECT_EQ((*f)(2, 0, 0), 30);
}

TEST(Function, CallsOtherFunctions) {
    const auto sphere = sphereField();
    Function::Builder b({"a"});
    b.emit(FunctionOp::Parameter, 0);
    b.emit(FunctionOp::Constant, 0, 0, 0.0);
    b.emit(FunctionOp::Constant, 0, 0, 0.0);
    b.emit(FunctionOp::Call, b.addCall(sphere));
    b.emit(FunctionOp::MultiplyConstant, 0, 0, 2.0);
    const auto f = b.finish();
    const double argument = 3.0;
    EXPECT_DOUBLE_EQ(f->evaluate(&argument), 16.0);
}

TEST(Function, InternalFunctionsHaveTheirParameters) {
    const auto torus = Function::internal(70);  // f_torus: x, y, z, major, minor
    ASSERT_TRUE(torus);
    EXPECT_EQ(torus->parameterCount(), 5);
    EXPECT_FALSE(Function::internal(79));
    EXPECT_FALSE(Function::internal(-1));
}

}  // namespace
}  // namespace povtrace
