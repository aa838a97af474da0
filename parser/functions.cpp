// User functions: POV-Ray's function language, compiled to scene/function.h's stack machine.
//
// The function language is not the ordinary expression language. Its grammar, lowest precedence
// first, as POV-Ray 3.7 reads it:
//   OR:      AND { '|' AND }
//   AND:     CMP { '&' CMP }                    ('&' binds tighter than '|', unlike in expressions)
//   CMP:     SUM { ('=' | '!=' | '<' | '<=' | '>' | '>=') SUM }
//   SUM:     PRODUCT { ('+' | '-') PRODUCT }
//   PRODUCT: UNARY { ('*' | '/') UNARY }
//   UNARY:   ['+' | '-'] OPERAND                (one sign only: `--x` is an error; no '!', no '?:')
//   OPERAND: number | x y z u v | parameter | declared float | pi | clock
//          | built-in '(' ARGS ')' | function '(' ARGS ')' | vector-function '(' ARGS ')' '.' member
//          | '(' OR ')'
// Comparisons and logic are exact (no epsilon, unlike the parser's own), and give 1 or 0.
// Declared floats are read when the function is compiled: redeclaring one later changes nothing.
// Constant subexpressions are folded, division by a constant becomes multiplication by its inverse
// (as POV-Ray compiles it), and dividing by a constant zero is an error.

#include "parser/array.h"
#include "parser/parser.h"
#include "scene/spline.h"
#include "scene/vector_functions.h"
#include "texture/texture_functions.h"

#include <cmath>
#include <optional>

namespace povtrace {

namespace {

// How a built-in is compiled, by its keyword.
struct FunctionBuiltin {
    enum class Kind { Math1, Math2, Absolute, Radians, Degrees, Minimum, Maximum, Select, Sum, Product };
    Kind kind;
    int math = 0;  // MathFunction1 or MathFunction2
};

std::optional<FunctionBuiltin> functionBuiltin(Keyword keyword) {
    using K = FunctionBuiltin::Kind;
    using M1 = MathFunction1;
    using M2 = MathFunction2;
    switch (keyword) {
    case Keyword::Sin: return FunctionBuiltin{K::Math1, int(M1::Sin)};
    case Keyword::Cos: return FunctionBuiltin{K::Math1, int(M1::Cos)};
    case Keyword::Tan: return FunctionBuiltin{K::Math1, int(M1::Tan)};
    case Keyword::Asin: return FunctionBuiltin{K::Math1, int(M1::Asin)};
    case Keyword::Acos: return FunctionBuiltin{K::Math1, int(M1::Acos)};
    case Keyword::Atan: return FunctionBuiltin{K::Math1, int(M1::Atan)};
    case Keyword::Sinh: return FunctionBuiltin{K::Math1, int(M1::Sinh)};
    case Keyword::Cosh: return FunctionBuiltin{K::Math1, int(M1::Cosh)};
    case Keyword::Tanh: return FunctionBuiltin{K::Math1, int(M1::Tanh)};
    case Keyword::Asinh: return FunctionBuiltin{K::Math1, int(M1::Asinh)};
    case Keyword::Acosh: return FunctionBuiltin{K::Math1, int(M1::Acosh)};
    case Keyword::Atanh: return FunctionBuiltin{K::Math1, int(M1::Atanh)};
    case Keyword::Int: return FunctionBuiltin{K::Math1, int(M1::Int)};
    case Keyword::Floor: return FunctionBuiltin{K::Math1, int(M1::Floor)};
    case Keyword::Ceil: return FunctionBuiltin{K::Math1, int(M1::Ceil)};
    case Keyword::Sqrt: return FunctionBuiltin{K::Math1, int(M1::Sqrt)};
    case Keyword::Exp: return FunctionBuiltin{K::Math1, int(M1::Exp)};
    case Keyword::Ln: return FunctionBuiltin{K::Math1, int(M1::Ln)};
    case Keyword::Log: return FunctionBuiltin{K::Math1, int(M1::Log)};
    case Keyword::Atan2: return FunctionBuiltin{K::Math2, int(M2::Atan2)};
    case Keyword::Pow: return FunctionBuiltin{K::Math2, int(M2::Pow)};
    case Keyword::Mod: return FunctionBuiltin{K::Math2, int(M2::Mod)};
    case Keyword::Div: return FunctionBuiltin{K::Math2, int(M2::Div)};
    case Keyword::Abs: return FunctionBuiltin{K::Absolute};
    case Keyword::Radians: return FunctionBuiltin{K::Radians};
    case Keyword::Degrees: return FunctionBuiltin{K::Degrees};
    case Keyword::Min: return FunctionBuiltin{K::Minimum};
    case Keyword::Max: return FunctionBuiltin{K::Maximum};
    case Keyword::Select: return FunctionBuiltin{K::Select};
    case Keyword::Sum: return FunctionBuiltin{K::Sum};
    case Keyword::Prod: return FunctionBuiltin{K::Product};
    default: return std::nullopt;
    }
}

// The component `.x`, `.red`, ... selects of a vector function's value; -1 for gray, -2 for none.
int memberIndex(Keyword keyword) {
    switch (keyword) {
    case Keyword::X: case Keyword::U: case Keyword::Red: return 0;
    case Keyword::Y: case Keyword::V: case Keyword::Green: return 1;
    case Keyword::Z: case Keyword::Blue: return 2;
    case Keyword::T: case Keyword::Filter: return 3;
    case Keyword::Transmit: return 4;
    case Keyword::Gray: return -1;
    default: return -2;
    }
}

bool isComparison(TokenKind kind) {
    return kind == TokenKind::Equal || kind == TokenKind::NotEqual || kind == TokenKind::LeftAngle ||
           kind == TokenKind::RightAngle || kind == TokenKind::LessEqual || kind == TokenKind::GreaterEqual;
}

FunctionOp comparisonOp(TokenKind kind) {
    switch (kind) {
    case TokenKind::Equal: return FunctionOp::Equal;
    case TokenKind::NotEqual: return FunctionOp::NotEqual;
    case TokenKind::LeftAngle: return FunctionOp::Less;
    case TokenKind::RightAngle: return FunctionOp::Greater;
    case TokenKind::LessEqual: return FunctionOp::LessEqual;
    default: return FunctionOp::GreaterEqual;
    }
}

// A binary op on two constants, as the machine would compute it.
double foldBinary(FunctionOp op, double a, double b) {
    switch (op) {
    case FunctionOp::Add: return a + b;
    case FunctionOp::Subtract: return a - b;
    case FunctionOp::Multiply: return a * b;
    case FunctionOp::Divide: return a / b;
    case FunctionOp::Equal: return a == b;
    case FunctionOp::NotEqual: return a != b;
    case FunctionOp::Less: return a < b;
    case FunctionOp::LessEqual: return a <= b;
    case FunctionOp::Greater: return a > b;
    case FunctionOp::GreaterEqual: return a >= b;
    case FunctionOp::And: return (a != 0.0) && (b != 0.0);
    case FunctionOp::Or: return (a != 0.0) || (b != 0.0);
    case FunctionOp::Minimum: return b < a ? b : a;
    case FunctionOp::Maximum: return b > a ? b : a;
    default: return 0.0;
    }
}

}  // namespace

// Reads one function body into an expression tree (folding constants as it goes), then emits it.
class FunctionCompiler {
public:
    FunctionCompiler(Parser& parser, std::vector<std::string> parameters)
        : parser_(parser), parameters_(std::move(parameters)), start_(parser.peek().location) {
        // x and u share the first parameter called x or u, y and v the first called y or v; POV-Ray
        // loads the registers from each matching parameter in turn, so the last one wins.
        for (int i = 0; i < int(parameters_.size()); ++i) {
            const std::string& p = parameters_[std::size_t(i)];
            if (p == "x" || p == "u") axisSlots_[0] = i;
            if (p == "y" || p == "v") axisSlots_[1] = i;
            if (p == "z") axisSlots_[2] = i;
        }
    }

    // The expression up to the '}' that closes the body (left to be read).
    std::shared_ptr<const Function> compile() {
        const int root = parseOr();
        Function::Builder builder(parameters_);
        emit(builder, root);
        if (builder.overflowed())
            throw SceneError(start_, "this function is too deeply nested to compile");
        return builder.finish();
    }

private:
    enum class NodeKind { Constant, Parameter, Local, Binary, Unary, Math1, Math2, Select, Loop, Call, VectorCall };
    struct Node {
        NodeKind kind = NodeKind::Constant;
        double value = 0.0;                 // Constant; Loop: the neutral element
        FunctionOp op = FunctionOp::Add;    // Binary, Unary (Negate, Absolute, MultiplyConstant), Loop
        int index = 0;                      // Parameter, Local, Math1, Math2; VectorCall: the member
        std::vector<int> children;
        std::shared_ptr<const Function> callee;
        std::shared_ptr<const VectorFunction> vectorCallee;
        SourceLocation where;
    };

    static Node makeNode(NodeKind kind, double value = 0.0) {
        Node node;
        node.kind = kind;
        node.value = value;
        return node;
    }

    int add(Node node) {
        nodes_.push_back(std::move(node));
        return int(nodes_.size()) - 1;
    }
    int constant(double value) { return add(makeNode(NodeKind::Constant, value)); }
    bool isConstant(int n) const { return nodes_[std::size_t(n)].kind == NodeKind::Constant; }
    double valueOf(int n) const { return nodes_[std::size_t(n)].value; }

    int binary(FunctionOp op, int left, int right, SourceLocation where) {
        if (isConstant(left) && isConstant(right)) return constant(foldBinary(op, valueOf(left), valueOf(right)));
        Node node = makeNode(NodeKind::Binary);
        node.op = op;
        node.children = {left, right};
        node.where = where;
        return add(std::move(node));
    }

    int unary(FunctionOp op, int operand, double k = 0.0) {
        if (isConstant(operand)) {
            const double v = valueOf(operand);
            return constant(op == FunctionOp::Negate ? -v : op == FunctionOp::Absolute ? std::fabs(v) : v * k);
        }
        Node node = makeNode(NodeKind::Unary, k);
        node.op = op;
        node.children = {operand};
        return add(std::move(node));
    }

    // ---- Grammar rules

    int parseOr() {
        int left = parseAnd();
        while (parser_.peek().is(TokenKind::Bar)) {
            const Token op = parser_.take();
            left = binary(FunctionOp::Or, left, parseAnd(), op.location);
        }
        return left;
    }

    int parseAnd() {
        int left = parseComparison();
        while (parser_.peek().is(TokenKind::Ampersand)) {
            const Token op = parser_.take();
            left = binary(FunctionOp::And, left, parseComparison(), op.location);
        }
        return left;
    }

    int parseComparison() {
        int left = parseAdditive();
        while (isComparison(parser_.peek().kind)) {
            const Token op = parser_.take();
            left = binary(comparisonOp(op.kind), left, parseAdditive(), op.location);
        }
        return left;
    }

    int parseAdditive() {
        int left = parseMultiplicative();
        for (;;) {
            const TokenKind kind = parser_.peek().kind;
            if (kind != TokenKind::Plus && kind != TokenKind::Minus) return left;
            const Token op = parser_.take();
            left = binary(kind == TokenKind::Plus ? FunctionOp::Add : FunctionOp::Subtract, left, parseMultiplicative(),
                          op.location);
        }
    }

    int parseMultiplicative() {
        int left = parseUnary();
        for (;;) {
            const TokenKind kind = parser_.peek().kind;
            if (kind != TokenKind::Star && kind != TokenKind::Slash) return left;
            const Token op = parser_.take();
            const int right = parseUnary();
            if (kind == TokenKind::Slash && isConstant(right) && valueOf(right) == 0.0 && !isConstant(left))
                throw SceneError(op.location, "division by zero");
            left = binary(kind == TokenKind::Star ? FunctionOp::Multiply : FunctionOp::Divide, left, right, op.location);
        }
    }

    int parseUnary() {
        const Token& next = parser_.peek();
        if (next.is(TokenKind::Plus)) {
            parser_.take();
            return parseOperand();
        }
        if (next.is(TokenKind::Minus)) {
            parser_.take();
            return unary(FunctionOp::Negate, parseOperand());
        }
        return parseOperand();
    }

    int parseOperand() {
        const Token token = parser_.take();
        switch (token.kind) {
        case TokenKind::Number: return constant(token.number);
        case TokenKind::LeftParen: {
            const int inner = parseOr();
            parser_.expect(TokenKind::RightParen, "to close the parenthesis");
            return inner;
        }
        case TokenKind::Identifier: return parseIdentifier(token);
        case TokenKind::Keyword: break;
        default: parser_.unexpected(token, "an operand (a number, a parameter, a declared float or a function call)");
        }
        switch (token.keyword) {
        case Keyword::X: case Keyword::U: return axis(0);
        case Keyword::Y: case Keyword::V: return axis(1);
        case Keyword::Z: return axis(2);
        case Keyword::Pi: return constant(M_PI);
        case Keyword::Tau: return constant(2.0 * M_PI);
        default: break;
        }
        if (const auto value = frameConstant(token.keyword)) return constant(*value);
        if (const auto builtin = functionBuiltin(token.keyword)) return parseBuiltin(token, *builtin);
        parser_.unexpected(token, "an operand (a number, a parameter, a declared float or a function call)");
    }

    // The animation's and the picture's numbers that a function may name, as POV-Ray's function
    // compiler takes them: constants fixed when the function is declared. (version, clock_on and
    // the boolean words are not among them: POV-Ray rejects those in a function.)
    std::optional<double> frameConstant(Keyword keyword) const {
        const auto& frame = parser_.options_.frame;
        switch (keyword) {
        case Keyword::Clock: return frame.clock;
        case Keyword::ClockDelta: return frame.clockDelta;
        case Keyword::InitialClock: return frame.initialClock;
        case Keyword::FinalClock: return frame.finalClock;
        case Keyword::FrameNumber: return double(frame.frameNumber);
        case Keyword::InitialFrame: return double(frame.initialFrame);
        case Keyword::FinalFrame: return double(frame.finalFrame);
        case Keyword::ImageWidth: return double(parser_.options_.imageWidth);
        case Keyword::ImageHeight: return double(parser_.options_.imageHeight);
        default: return std::nullopt;
        }
    }

    int axis(int which) {
        const int slot = axisSlots_[which];
        if (slot < 0) return constant(0.0);
        Node node = makeNode(NodeKind::Parameter);
        node.index = slot;
        return add(std::move(node));
    }

    int parseIdentifier(const Token& name) {
        for (int i = 0; i < int(parameters_.size()); ++i) {
            if (parameters_[std::size_t(i)] != name.text) continue;
            Node node = makeNode(NodeKind::Parameter);
            node.index = i;
            return add(std::move(node));
        }
        if (const Symbol* symbol = parser_.symbols_.lookup(name.text); symbol && symbol->value) {
            const Value& value = *symbol->value;
            if (value.isFloat()) return constant(value.number());
            if (value.kind() == Value::Kind::Thing) {
                const auto& thing = value.thing()->thing;
                if (const auto* f = std::get_if<std::shared_ptr<const Function>>(&thing)) return parseCall(name, *f);
                if (const auto* v = std::get_if<std::shared_ptr<const VectorFunction>>(&thing))
                    return parseVectorCall(name, *v);
            }
            throw SceneError(name.location, "'" + name.text + "' is a " + value.kindName() +
                                                "; a function can use only floats, parameters and functions");
        }
        for (auto local = locals_.rbegin(); local != locals_.rend(); ++local) {
            if (local->first != name.text) continue;
            Node node = makeNode(NodeKind::Local);
            node.index = local->second;
            return add(std::move(node));
        }
        throw SceneError(name.location, "undeclared identifier '" + name.text +
                                            "' (a function can use its parameters and declared floats)");
    }

    // '(' arguments ')', comma-separated.
    std::vector<int> parseArguments(const Token& function) {
        parser_.expect(TokenKind::LeftParen, ("after " + function.text).c_str());
        std::vector<int> arguments{parseOr()};
        while (parser_.accept(TokenKind::Comma)) arguments.push_back(parseOr());
        parser_.expect(TokenKind::RightParen, ("to close " + function.text + "'s arguments").c_str());
        return arguments;
    }

    void checkCount(const Token& function, std::size_t count, std::size_t least, std::size_t most) {
        if (count >= least && count <= most) return;
        std::string expected = least == most ? std::to_string(least) : most == SIZE_MAX ? "at least " + std::to_string(least)
                                                                   : std::to_string(least) + " or " + std::to_string(most);
        throw SceneError(function.location, "'" + function.text + "' takes " + expected + " argument" +
                                                (least == 1 && most == 1 ? "" : "s") + ", not " + std::to_string(count));
    }

    int parseCall(const Token& name, const std::shared_ptr<const Function>& callee) {
        std::vector<int> arguments = parseArguments(name);
        if (int(arguments.size()) != callee->parameterCount())
            throw SceneError(name.location, "'" + name.text + "' takes " + std::to_string(callee->parameterCount()) +
                                                " arguments, not " + std::to_string(arguments.size()));
        Node node = makeNode(NodeKind::Call);
        node.children = std::move(arguments);
        node.callee = callee;
        return add(std::move(node));
    }

    int parseVectorCall(const Token& name, const std::shared_ptr<const VectorFunction>& callee) {
        std::vector<int> arguments = parseArguments(name);
        if (int(arguments.size()) != callee->parameterCount())
            throw SceneError(name.location, "'" + name.text + "' takes " + std::to_string(callee->parameterCount()) +
                                                " arguments, not " + std::to_string(arguments.size()));
        // A vector function's value is used through one of its components.
        parser_.expect(TokenKind::Dot, ("after the vector function '" + name.text + "'").c_str());
        const Token member = parser_.take();
        const int index = member.is(TokenKind::Keyword) ? memberIndex(member.keyword) : -2;
        if (index == -2)
            parser_.unexpected(member, "a member (x, y, z, t, u, v, red, green, blue, filter, transmit, gray)");
        Node node = makeNode(NodeKind::VectorCall);
        node.children = std::move(arguments);
        node.vectorCallee = callee;
        node.index = index;
        return add(std::move(node));
    }

    int parseBuiltin(const Token& function, const FunctionBuiltin& builtin) {
        using K = FunctionBuiltin::Kind;
        if (builtin.kind == K::Sum || builtin.kind == K::Product) return parseLoop(function, builtin.kind == K::Sum);
        const std::vector<int> arguments = parseArguments(function);
        switch (builtin.kind) {
        case K::Math1: {
            checkCount(function, arguments.size(), 1, 1);
            const int a = arguments[0];
            if (isConstant(a)) return constant(applyMath1(MathFunction1(builtin.math), valueOf(a)));
            Node node = makeNode(NodeKind::Math1);
            node.index = builtin.math;
            node.children = {a};
            return add(std::move(node));
        }
        case K::Math2: {
            checkCount(function, arguments.size(), 2, 2);
            if (isConstant(arguments[0]) && isConstant(arguments[1]))
                return constant(applyMath2(MathFunction2(builtin.math), valueOf(arguments[0]), valueOf(arguments[1])));
            if (MathFunction2(builtin.math) == MathFunction2::Pow && isConstant(arguments[1]) && valueOf(arguments[1]) == 2.0)
                return unary(FunctionOp::Square, arguments[0]);
            Node node = makeNode(NodeKind::Math2);
            node.index = builtin.math;
            node.children = arguments;
            return add(std::move(node));
        }
        case K::Absolute: checkCount(function, arguments.size(), 1, 1); return unary(FunctionOp::Absolute, arguments[0]);
        case K::Radians:
            checkCount(function, arguments.size(), 1, 1);
            return unary(FunctionOp::MultiplyConstant, arguments[0], M_PI / 180.0);
        case K::Degrees:
            checkCount(function, arguments.size(), 1, 1);
            return unary(FunctionOp::MultiplyConstant, arguments[0], 180.0 / M_PI);
        case K::Minimum: case K::Maximum: {
            checkCount(function, arguments.size(), 2, SIZE_MAX);
            const FunctionOp op = builtin.kind == K::Minimum ? FunctionOp::Minimum : FunctionOp::Maximum;
            int result = arguments[0];
            for (std::size_t i = 1; i < arguments.size(); ++i) result = binary(op, result, arguments[i], function.location);
            return result;
        }
        case K::Select: {
            checkCount(function, arguments.size(), 3, 4);
            if (isConstant(arguments[0])) {
                const double c = valueOf(arguments[0]);
                if (c < 0.0) return arguments[1];
                if (arguments.size() == 3 || c == 0.0) return arguments[2];
                return arguments[3];
            }
            Node node = makeNode(NodeKind::Select);
            node.children = arguments;
            return add(std::move(node));
        }
        default: return constant(0.0);
        }
    }

    // sum(I, FROM, TO, EXPRESSION) and prod(...): EXPRESSION for I = FROM, FROM + 1, ... while I <= TO.
    int parseLoop(const Token& function, bool isSum) {
        parser_.expect(TokenKind::LeftParen, ("after " + function.text).c_str());
        const Token variable = parser_.take();
        // A declared identifier is its value here, not a name, as in POV-Ray.
        if (!variable.is(TokenKind::Identifier) || parser_.symbols_.lookup(variable.text))
            throw SceneError(variable.location, "expected the name of " + function.text + "'s local variable");
        parser_.expect(TokenKind::Comma, "after the local variable");
        const int from = parseOr();
        parser_.expect(TokenKind::Comma, ("between " + function.text + "'s arguments").c_str());
        const int to = parseOr();
        parser_.expect(TokenKind::Comma, ("between " + function.text + "'s arguments").c_str());
        const int slot = nextLocal_;
        nextLocal_ += 2;
        if (nextLocal_ > Function::kLocalCapacity)
            throw SceneError(function.location, "too many nested sum() and prod() loops in one function");
        locals_.emplace_back(variable.text, slot);
        const int body = parseOr();
        locals_.pop_back();
        parser_.expect(TokenKind::RightParen, ("to close " + function.text + "'s arguments").c_str());
        Node node = makeNode(NodeKind::Loop, isSum ? 0.0 : 1.0);
        node.op = isSum ? FunctionOp::Add : FunctionOp::Multiply;
        node.index = slot;
        node.children = {from, to, body};
        return add(std::move(node));
    }

    // ---- Emission

    void emit(Function::Builder& b, int n) {
        const Node& node = nodes_[std::size_t(n)];
        switch (node.kind) {
        case NodeKind::Constant: b.emit(FunctionOp::Constant, 0, 0, node.value); return;
        case NodeKind::Parameter: b.emit(FunctionOp::Parameter, node.index); return;
        case NodeKind::Local: b.emit(FunctionOp::Local, node.index); return;
        case NodeKind::Unary:
            emit(b, node.children[0]);
            b.emit(node.op, 0, 0, node.value);
            return;
        case NodeKind::Binary: return emitBinary(b, node);
        case NodeKind::Math1:
            emit(b, node.children[0]);
            b.emit(FunctionOp::Math1, node.index);
            return;
        case NodeKind::Math2:
            emit(b, node.children[0]);
            emit(b, node.children[1]);
            b.emit(FunctionOp::Math2, node.index);
            return;
        case NodeKind::Select: return emitSelect(b, node);
        case NodeKind::Loop: return emitLoop(b, node);
        case NodeKind::Call: {
            for (const int argument : node.children) emit(b, argument);
            b.emit(FunctionOp::Call, b.addCall(node.callee));
            return;
        }
        case NodeKind::VectorCall: {
            for (const int argument : node.children) emit(b, argument);
            const int callee = b.addVectorCall(node.vectorCallee);
            if (node.index < 0) b.emit(FunctionOp::CallVectorGray, callee);
            else b.emit(FunctionOp::CallVector, callee, node.index);
            return;
        }
        }
    }

    void emitBinary(Function::Builder& b, const Node& node) {
        emit(b, node.children[0]);
        const int right = node.children[1];
        if (isConstant(right)) {
            const double k = valueOf(right);
            switch (node.op) {
            case FunctionOp::Add: if (k != 0.0) b.emit(FunctionOp::AddConstant, 0, 0, k); return;
            case FunctionOp::Subtract: if (k != 0.0) b.emit(FunctionOp::AddConstant, 0, 0, -k); return;
            case FunctionOp::Multiply: if (k != 1.0) b.emit(FunctionOp::MultiplyConstant, 0, 0, k); return;
            case FunctionOp::Divide:
                if (k == 0.0) throw SceneError(node.where, "division by zero");
                if (k != 1.0) b.emit(FunctionOp::MultiplyConstant, 0, 0, 1.0 / k);
                return;
            default: break;
            }
        }
        emit(b, right);
        b.emit(node.op);
    }

    // select(C, A, B[, D]): A when C < 0, B when C = 0 (or C >= 0 without D), D when C > 0.
    void emitSelect(Function::Builder& b, const Node& node) {
        emit(b, node.children[0]);
        const int branch = b.emit(FunctionOp::Branch);
        const int depth = b.depth();
        emit(b, node.children[1]);
        const int skipLess = b.emit(FunctionOp::Jump);
        b.setDepth(depth);
        const int equalAt = b.here();
        emit(b, node.children[2]);
        int greaterAt = equalAt;
        int skipEqual = -1;
        if (node.children.size() == 4) {
            skipEqual = b.emit(FunctionOp::Jump);
            b.setDepth(depth);
            greaterAt = b.here();
            emit(b, node.children[3]);
        }
        const int end = b.here();
        b.patch(branch, equalAt, greaterAt);
        b.patch(skipLess, end);
        if (skipEqual >= 0) b.patch(skipEqual, end);
    }

    void emitLoop(Function::Builder& b, const Node& node) {
        emit(b, node.children[0]);
        b.emit(FunctionOp::StoreLocal, node.index);
        emit(b, node.children[1]);
        b.emit(FunctionOp::StoreLocal, node.index + 1);
        b.emit(FunctionOp::Constant, 0, 0, node.value);
        const int test = b.emit(FunctionOp::LoopTest, node.index);
        emit(b, node.children[2]);
        b.emit(node.op);
        b.emit(FunctionOp::Increment, node.index);
        b.emit(FunctionOp::Jump, test);
        b.patch(test, node.index, b.here());
    }

    Parser& parser_;
    std::vector<std::string> parameters_;
    int axisSlots_[3] = {-1, -1, -1};
    std::vector<Node> nodes_;
    std::vector<std::pair<std::string, int>> locals_;  // sum/prod variables in scope, innermost last
    int nextLocal_ = 0;
    SourceLocation start_;
};

// ---------------------------------------------------------------------------------------------------

// FUNCTION: function [ '(' PARAMETER { [','] PARAMETER } ')' ] '{' BODY '}'
// BODY: internal '(' N ')' | pattern { ... } | pigment { ... } | transform { ... } | spline { ... }
//     | EXPRESSION
Value Parser::parseFunctionDeclaration() {
    const Token keyword = expect(TokenKind::Keyword, "'function'");
    std::vector<std::string> parameters;
    if (accept(TokenKind::LeftParen)) {
        do {
            const Token name = take();
            const bool axis = name.is(Keyword::X) || name.is(Keyword::Y) || name.is(Keyword::Z) || name.is(Keyword::U) ||
                              name.is(Keyword::V);
            // A declared identifier is its value, not a name, so it cannot be a parameter.
            if (!axis && (!name.is(TokenKind::Identifier) || symbols_.lookup(name.text)))
                unexpected(name, "a parameter name");
            if (int(parameters.size()) == kMaxFunctionParameters)
                throw SceneError(name.location, "a function has at most " + std::to_string(kMaxFunctionParameters) +
                                                    " parameters");
            parameters.push_back(name.text);
            acceptComma();
        } while (!accept(TokenKind::RightParen));
    }
    const bool defaultParameters = parameters.empty();
    if (defaultParameters) parameters = {"x", "y", "z"};
    expect(TokenKind::LeftBrace, "to start the function's body");

    const auto asValue = [](auto function) {
        return Value(std::make_shared<const DeclaredThing>(DeclaredThing{std::move(function)}));
    };
    // What a pattern or pigment function cannot look up is reported where the function is called, not
    // here, since functions.inc declares many that a scene never calls.
    struct DeferReports {
        int& count;
        explicit DeferReports(int& c) : count(c) { ++count; }
        ~DeferReports() { --count; }
    };
    std::optional<Value> result;
    const Token& first = peek();
    if (first.is(Keyword::Internal)) {
        const Token internal = take();
        expect(TokenKind::LeftParen, "after internal");
        const double number = parseFloat();
        expect(TokenKind::RightParen, "to close internal()");
        auto function = Function::internal(int(number));
        if (!function) throw SceneError(internal.location, "function 'internal(" + std::to_string(int(number)) + ")' does not exist");
        result = asValue(std::shared_ptr<const Function>(std::move(function)));
    } else if (first.is(Keyword::Pattern)) {
        // pattern { PATTERN [MODIFIERS] }, read as a pigment's body: the pattern's value at x, y, z.
        take();
        expect(TokenKind::LeftBrace, "after 'pattern'");
        Pigment holder;
        {
            const DeferReports defer(deferredReports_);
            parsePigmentBody(holder, PatternContext::Pigment);
        }
        expect(TokenKind::RightBrace, "to close the pattern");
        Function::Builder builder({"x", "y", "z"});
        for (int i = 0; i < 3; ++i) builder.emit(FunctionOp::Parameter, i);
        builder.emit(FunctionOp::CallVector, builder.addVectorCall(std::make_shared<PatternValueFunction>(holder.pattern)), 0);
        result = asValue(builder.finish());
    } else if (first.is(Keyword::Pigment)) {
        // POV-Ray's default pigment to start from, not #default's.
        Pigment pigment;
        {
            const DeferReports defer(deferredReports_);
            parsePigment(pigment);
        }
        result = asValue(std::shared_ptr<const VectorFunction>(std::make_shared<PigmentColorFunction>(std::move(pigment))));
    } else if (first.is(Keyword::Transform)) {
        take();
        result = asValue(std::shared_ptr<const VectorFunction>(std::make_shared<TransformFunction>(parseTransformBlock())));
    } else if (first.is(Keyword::Spline)) {
        result = asValue(parseSplineFunction());
    } else {
        FunctionCompiler compiler(*this, parameters);
        result = asValue(compiler.compile());
    }
    expect(TokenKind::RightBrace, "to close the function's body");
    (void)keyword;
    return *result;
}

std::shared_ptr<const Function> Parser::parseFloatFunction() {
    const Token& keyword = peek();
    const SourceLocation where = keyword.location;
    const Value value = parseFunctionDeclaration();
    const auto* function = std::get_if<std::shared_ptr<const Function>>(&value.thing()->thing);
    if (!function) throw SceneError(where, "expected a float function, found a vector function");
    return *function;
}

std::shared_ptr<const VectorFunction> Parser::parseSplineFunction() {
    return std::make_shared<SplineFunction>(parseSpline());
}

bool Parser::isFunction(const Value& value) {
    if (value.kind() != Value::Kind::Thing) return false;
    const auto& thing = value.thing()->thing;
    return std::holds_alternative<std::shared_ptr<const Function>>(thing) ||
           std::holds_alternative<std::shared_ptr<const VectorFunction>>(thing);
}

// CALL: NAME '(' FLOAT { [','] FLOAT } ')', exactly as many floats as the function has parameters.
Value Parser::callFunction(const Token& name, const Value& value) {
    const auto& thing = value.thing()->thing;
    const auto* function = std::get_if<std::shared_ptr<const Function>>(&thing);
    const auto* vector = std::get_if<std::shared_ptr<const VectorFunction>>(&thing);
    const int count = function ? (*function)->parameterCount() : (*vector)->parameterCount();
    expect(TokenKind::LeftParen, ("to call the function '" + name.text + "'").c_str());
    double arguments[kMaxFunctionParameters] = {};
    for (int i = 0; i < count; ++i) {
        if (i > 0) acceptComma();
        arguments[i] = parseFloat();
    }
    // Taken raw: what follows the call is operator position (see peekOperator).
    if (!peekOperator().is(TokenKind::RightParen)) expect(TokenKind::RightParen, "to close the function call");
    takeRaw();
    const bool supported = function ? (*function)->supported() : (*vector)->supported();
    if (!supported)
        throw SceneError(name.location, "'" + name.text +
                                            "' is built on a pattern or pigment, and evaluating those in functions is "
                                            "not supported yet");
    const FunctionContext context = currentFunctionContext();
    if (function) return Value((*function)->evaluate(arguments, context));
    double result[5] = {};
    (*vector)->evaluate(arguments, result, context);
    if ((*vector)->resultSize() == 5) return Value(ColorValue{{result[0], result[1], result[2], result[3], result[4]}});
    VectorValue v;
    v.size = std::max(2, (*vector)->resultSize());
    for (int i = 0; i < v.size; ++i) v[i] = result[i];
    return Value(v);
}

}  // namespace povtrace
