#include "scene/function.h"

#include "scene/function_library.h"

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// C's (int) conversion as x86-64 performs it: truncation, and INT_MIN for what does not fit.
double truncateToInt(double value) {
    if (!(value > -2147483649.0 && value < 2147483648.0)) return -2147483648.0;
    return double(static_cast<int>(value));
}

// How many operands each op takes and leaves, for the builder's depth count. Calls are counted by
// the builder itself, from the callee's parameter count.
struct StackEffect {
    int pops, pushes;
};

StackEffect stackEffect(FunctionOp op) {
    switch (op) {
    case FunctionOp::Constant: case FunctionOp::Parameter: case FunctionOp::Local: return {0, 1};
    case FunctionOp::StoreLocal: case FunctionOp::Branch: return {1, 0};
    case FunctionOp::Add: case FunctionOp::Subtract: case FunctionOp::Multiply: case FunctionOp::Divide:
    case FunctionOp::Equal: case FunctionOp::NotEqual: case FunctionOp::Less: case FunctionOp::LessEqual:
    case FunctionOp::Greater: case FunctionOp::GreaterEqual: case FunctionOp::And: case FunctionOp::Or:
    case FunctionOp::Math2: case FunctionOp::Minimum: case FunctionOp::Maximum: return {2, 1};
    case FunctionOp::Return: return {1, 0};
    default: return {0, 0};  // ops that change the top in place, jumps, loop control
    }
}

}  // namespace

double applyMath1(MathFunction1 f, double x) {
    switch (f) {
    case MathFunction1::Sin: return std::sin(x);
    case MathFunction1::Cos: return std::cos(x);
    case MathFunction1::Tan: return std::tan(x);
    case MathFunction1::Asin: return std::asin(x);
    case MathFunction1::Acos: return std::acos(x);
    case MathFunction1::Atan: return std::atan(x);
    case MathFunction1::Sinh: return std::sinh(x);
    case MathFunction1::Cosh: return std::cosh(x);
    case MathFunction1::Tanh: return std::tanh(x);
    case MathFunction1::Asinh: return std::asinh(x);
    case MathFunction1::Acosh: return std::acosh(x);
    case MathFunction1::Atanh: return std::atanh(x);
    case MathFunction1::Int: return truncateToInt(x);
    case MathFunction1::Floor: return std::floor(x);
    case MathFunction1::Ceil: return std::ceil(x);
    case MathFunction1::Sqrt: return std::sqrt(x);
    case MathFunction1::Exp: return std::exp(x);
    case MathFunction1::Ln: return std::log(x);
    case MathFunction1::Log: return std::log10(x);
    }
    return 0.0;
}

double applyMath2(MathFunction2 f, double a, double b) {
    switch (f) {
    case MathFunction2::Atan2: return std::atan2(a, b);
    case MathFunction2::Pow: return std::pow(a, b);
    case MathFunction2::Mod: return std::fmod(a, b);
    case MathFunction2::Div: return truncateToInt(a / b);
    }
    return 0.0;
}

double Function::operator()(double x, double y, double z, const FunctionContext& context) const {
    if (parameterCount() <= 3) {
        const double arguments[3] = {x, y, z};
        return evaluate(arguments, context);
    }
    double arguments[kMaxFunctionParameters] = {x, y, z};
    return evaluate(arguments, context);
}

double Function::evaluate(const double* arguments, const FunctionContext& context) const {
    if (internal_ >= 0) {
        // Library functions may overwrite their arguments (they rotate x and y in place, as POV-Ray's
        // do), so they get a copy.
        const InternalFunction& library = internalFunctions()[std::size_t(internal_)];
        double copy[kMaxFunctionParameters];
        std::copy(arguments, arguments + library.parameterCount, copy);
        return library.evaluate(copy, context);
    }

    // The top of the stack lives in `top`, the values below it in stack[1 .. sp - 1] (stack[0] holds
    // the meaningless value that sat in `top` before the first push): one memory access less per op.
    double stack[kStackCapacity];
    double locals[kLocalCapacity];
    double top = 0.0;
    int sp = 0;
    const auto push = [&](double v) {
        stack[sp++] = top;
        top = v;
    };
    const auto pop = [&] { return stack[--sp]; };
    const FunctionInstruction* const program = code_.data();
    for (int pc = 0;; ++pc) {
        const FunctionInstruction& in = program[pc];
        switch (in.op) {
        case FunctionOp::Constant: push(in.k); break;
        case FunctionOp::Parameter: push(arguments[in.a]); break;
        case FunctionOp::Local: push(locals[in.a]); break;
        case FunctionOp::StoreLocal: locals[in.a] = top; top = pop(); break;
        case FunctionOp::Add: top = pop() + top; break;
        case FunctionOp::Subtract: top = pop() - top; break;
        case FunctionOp::Multiply: top = pop() * top; break;
        case FunctionOp::Divide: top = pop() / top; break;
        case FunctionOp::AddConstant: top += in.k; break;
        case FunctionOp::MultiplyConstant: top *= in.k; break;
        case FunctionOp::Negate: top = -top; break;
        case FunctionOp::Absolute: top = std::fabs(top); break;
        case FunctionOp::Square: top *= top; break;
        case FunctionOp::Equal: top = pop() == top; break;
        case FunctionOp::NotEqual: top = pop() != top; break;
        case FunctionOp::Less: top = pop() < top; break;
        case FunctionOp::LessEqual: top = pop() <= top; break;
        case FunctionOp::Greater: top = pop() > top; break;
        case FunctionOp::GreaterEqual: top = pop() >= top; break;
        case FunctionOp::And: { const double a = pop(); top = (a != 0.0) && (top != 0.0); break; }
        case FunctionOp::Or: { const double a = pop(); top = (a != 0.0) || (top != 0.0); break; }
        case FunctionOp::Math1: top = applyMath1(MathFunction1(in.a), top); break;
        case FunctionOp::Math2: { const double a = pop(); top = applyMath2(MathFunction2(in.a), a, top); break; }
        case FunctionOp::Minimum: { const double a = pop(); top = top < a ? top : a; break; }
        case FunctionOp::Maximum: { const double a = pop(); top = top > a ? top : a; break; }
        case FunctionOp::Jump: pc = in.a - 1; break;
        case FunctionOp::Branch: {
            const double c = top;
            top = pop();
            if (c == 0.0) pc = in.a - 1;
            else if (c > 0.0) pc = in.b - 1;
            break;
        }
        case FunctionOp::LoopTest:
            if (locals[in.a] > locals[in.a + 1]) pc = in.b - 1;
            break;
        case FunctionOp::Increment: locals[in.a] += 1.0; break;
        case FunctionOp::Call: case FunctionOp::CallVector: case FunctionOp::CallVectorGray: {
            // The arguments must lie in one array: the top joins the others, then the call's value
            // takes the place of the first argument.
            stack[sp] = top;
            const bool isFloat = in.op == FunctionOp::Call;
            const int count = isFloat ? calls_[std::size_t(in.a)]->parameterCount()
                                      : vectorCalls_[std::size_t(in.a)]->parameterCount();
            const double* callArguments = &stack[sp + 1 - count];
            if (isFloat) {
                top = calls_[std::size_t(in.a)]->evaluate(callArguments, context);
            } else {
                double result[5] = {0, 0, 0, 0, 0};
                vectorCalls_[std::size_t(in.a)]->evaluate(callArguments, result, context);
                top = in.op == FunctionOp::CallVector ? result[in.b]
                                                      : result[0] * 0.297 + result[1] * 0.589 + result[2] * 0.114;
            }
            sp = sp + 1 - count;
            break;
        }
        case FunctionOp::Return: return top;
        }
    }
}

std::shared_ptr<const Function> Function::internal(int number) {
    const auto& library = internalFunctions();
    if (number < 0 || std::size_t(number) >= library.size()) return nullptr;
    auto function = std::make_shared<Function>();
    function->internal_ = number;
    const int count = library[std::size_t(number)].parameterCount;
    static const char* const names[] = {"x", "y", "z"};
    for (int i = 0; i < count; ++i) {
        std::string name = i < 3 ? names[i] : "p";
        if (i >= 3) name += std::to_string(i - 2);
        function->parameterNames_.push_back(std::move(name));
    }
    function->supported_ = library[std::size_t(number)].supported;
    return function;
}

// ---------------------------------------------------------------------------------------------------

Function::Builder::Builder(std::vector<std::string> parameterNames) {
    function_.parameterNames_ = std::move(parameterNames);
}

int Function::Builder::emit(FunctionOp op, std::int32_t a, std::int32_t b, double k) {
    StackEffect effect = stackEffect(op);
    if (op == FunctionOp::Call) effect = {function_.calls_[std::size_t(a)]->parameterCount(), 1};
    if (op == FunctionOp::CallVector || op == FunctionOp::CallVectorGray)
        effect = {function_.vectorCalls_[std::size_t(a)]->parameterCount(), 1};
    depth_ += effect.pushes - effect.pops;
    // A call's arguments are on the stack while it runs; its result takes the first one's place.
    maxDepth_ = std::max(maxDepth_, depth_);
    function_.code_.push_back({op, a, b, k});
    return here() - 1;
}

void Function::Builder::patch(int at, std::int32_t a, std::int32_t b) {
    function_.code_[std::size_t(at)].a = a;
    function_.code_[std::size_t(at)].b = b;
}

int Function::Builder::addCall(std::shared_ptr<const Function> callee) {
    if (!callee->supported()) function_.supported_ = false;
    function_.calls_.push_back(std::move(callee));
    return int(function_.calls_.size()) - 1;
}

int Function::Builder::addVectorCall(std::shared_ptr<const VectorFunction> callee) {
    if (!callee->supported()) function_.supported_ = false;
    function_.vectorCalls_.push_back(std::move(callee));
    return int(function_.vectorCalls_.size()) - 1;
}

int Function::Builder::allocateLocals(int count) {
    if (locals_ + count > kLocalCapacity) return -1;
    locals_ += count;
    return locals_ - count;
}

std::shared_ptr<const Function> Function::Builder::finish() {
    emit(FunctionOp::Return);
    return std::make_shared<const Function>(std::move(function_));
}

}  // namespace povtrace
