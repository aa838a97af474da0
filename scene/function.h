#pragma once
// User functions, compiled: what `function { ... }` declares and what isosurfaces, parametric
// surfaces and function patterns call millions of times per picture.
//
// A float function is a flat program for a small stack machine, held in one vector. Evaluating it
// touches no heap: the operand stack and the locals of sum() and prod() are fixed-size arrays on the
// C++ stack, sized at compile time (the compiler refuses a function that would not fit). Calls to
// other declared functions hold those functions by shared pointer, so a function stays valid
// however its name is redeclared later, as in POV-Ray, where a function bakes in what it calls.
//
// A vector function (`function { transform { ... } }`, `function { spline { ... } }`,
// `function { pigment { ... } }`) gives several values; float functions reach them by member access,
// `F(x, y, z).y`.
//
// Parameters: a function without a parameter list takes x, y, z. In the body, x and u name the same
// value, as do y and v: the first parameter called x or u (or 0 when there is none), as in POV-Ray.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace povtrace {

// Most parameters a function may have (POV-Ray's limit).
inline constexpr int kMaxFunctionParameters = 56;

// What a function may read of the scene besides its arguments.
struct FunctionContext {
    int noiseGenerator = 2;  // global_settings { noise_generator }: f_noise3d and friends
};

class VectorFunction {
public:
    virtual ~VectorFunction() = default;
    virtual int parameterCount() const = 0;
    // How many values evaluate() writes: 3 for transforms, 5 for pigments (rgbft), the key values'
    // size for splines.
    virtual int resultSize() const = 0;
    // `arguments` has parameterCount() values; `result` room for 5.
    virtual void evaluate(const double* arguments, double* result, const FunctionContext& context) const = 0;
    // False where the value cannot be computed yet (a pattern or pigment that cannot be looked up yet):
    // evaluate() then gives what it can, and the parser refuses to call it.
    virtual bool supported() const { return true; }
    // "transform", "spline", "pigment": what a message calls it.
    virtual std::string kindName() const = 0;
};

// The machine's instructions. Operands come from the stack top; `a` and `k` are immediate.
enum class FunctionOp : std::uint8_t {
    Constant,      // push k
    Parameter,     // push arguments[a]
    Local,         // push locals[a]
    StoreLocal,    // locals[a] = pop
    Add, Subtract, Multiply, Divide,
    AddConstant, MultiplyConstant,  // top op= k
    Negate, Absolute, Square,
    Equal, NotEqual, Less, LessEqual, Greater, GreaterEqual,
    And, Or,
    Math1,         // top = unary math function a (MathFunction1)
    Math2,         // second, top -> one value: math function a (MathFunction2)
    Minimum, Maximum,  // the smaller or larger of the two on top
    Jump,          // to a
    // select: pop the condition c; below 0 go on, equal to 0 jump to a, above 0 jump to b.
    Branch,
    // sum and prod loops: if locals[a] > locals[a + 1], jump to b.
    LoopTest,
    Increment,     // locals[a] += 1
    Call,          // pop the callee's arguments, push calls_[a]'s value
    CallVector,    // pop the callee's arguments, push component b of vectorCalls_[a]'s value
    CallVectorGray,// the same, pushing the gray value of the first three components
    Return,
};

// Unary math functions of the function language, in the order Math1 numbers them.
enum class MathFunction1 : std::int32_t {
    Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Asinh, Acosh, Atanh,
    Int, Floor, Ceil, Sqrt, Exp, Ln, Log,
};
enum class MathFunction2 : std::int32_t { Atan2, Pow, Mod, Div };

double applyMath1(MathFunction1 f, double x);
double applyMath2(MathFunction2 f, double a, double b);

struct FunctionInstruction {
    FunctionOp op = FunctionOp::Return;
    std::int32_t a = 0;
    std::int32_t b = 0;
    double k = 0.0;
};

class Function {
public:
    // Capacity of the operand stack and of the locals; the compiler keeps within them.
    static constexpr int kStackCapacity = 128;
    static constexpr int kLocalCapacity = 32;

    int parameterCount() const { return int(parameterNames_.size()); }
    const std::vector<std::string>& parameterNames() const { return parameterNames_; }

    // `arguments` holds parameterCount() values. Does not allocate.
    double evaluate(const double* arguments, const FunctionContext& context = {}) const;
    double evaluate(std::span<const double> arguments, const FunctionContext& context = {}) const {
        return evaluate(arguments.data(), context);
    }
    // For the common function of x, y, z. Extra parameters are 0.
    double operator()(double x, double y, double z, const FunctionContext& context = {}) const;

    // Whether evaluate() computes the value; false for functions built on a pattern or pigment that
    // cannot be evaluated yet (they give 0).
    bool supported() const { return supported_; }
    // The internal function's number for `function { internal(N) }`, else -1.
    int internalNumber() const { return internal_; }
    const std::vector<FunctionInstruction>& code() const { return code_; }

    // ---- Building (the parser's function compiler and the internal function library)
    class Builder;

    // `function { internal(N) }`: the library function N; nullptr when there is none.
    static std::shared_ptr<const Function> internal(int number);

private:
    std::vector<FunctionInstruction> code_;
    std::vector<std::shared_ptr<const Function>> calls_;
    std::vector<std::shared_ptr<const VectorFunction>> vectorCalls_;
    std::vector<std::string> parameterNames_;
    int internal_ = -1;
    bool supported_ = true;
};

// Emits a function's program, keeping track of the stack depth so that the finished function is known
// to fit its fixed-size stack.
class Function::Builder {
public:
    explicit Builder(std::vector<std::string> parameterNames);

    // The offset where the next instruction goes (for jumps).
    int here() const { return int(function_.code_.size()); }
    // Appends an instruction; returns its offset. Tracks the depth by what the op pops and pushes.
    int emit(FunctionOp op, std::int32_t a = 0, std::int32_t b = 0, double k = 0.0);
    void patch(int at, std::int32_t a, std::int32_t b = 0);
    int addCall(std::shared_ptr<const Function> callee);
    int addVectorCall(std::shared_ptr<const VectorFunction> callee);
    // The branches of a select or loop each leave one value: the depth is set back before each.
    int depth() const { return depth_; }
    void setDepth(int depth) { depth_ = depth; }
    // A new local slot (sum and prod use two); -1 when none is left.
    int allocateLocals(int count);
    void markUnsupported() { function_.supported_ = false; }

    // Whether the stack would not fit Function::kStackCapacity (the evaluator keeps one slot spare).
    bool overflowed() const { return maxDepth_ >= kStackCapacity; }
    std::shared_ptr<const Function> finish();

private:
    Function function_;
    int depth_ = 0;
    int maxDepth_ = 0;
    int locals_ = 0;
};

}  // namespace povtrace
