// Expressions: floats, vectors, colours and strings, with POV-Ray's operators and precedence
// (lowest first): ?:, |, &, comparisons, + -, * /, unary ! - +, then .x-style components.

#include "parser/array.h"

#include "geometry/bounds.h"
#include "geometry/intersect.h"
#include "parser/builtins.h"
#include "parser/parser.h"
#include "scene/noise.h"

#include <cmath>
#include <vector>

namespace povtrace {

namespace {

// Comparisons and logical operators give 1 or 0, as in POV-Ray.
Value truth(bool b) { return Value(b ? 1.0 : 0.0); }

// POV-Ray's tolerance for "equal" and for "true": 1e-11 is false, and 0.1 + 0.2 = 0.3.
constexpr double kEpsilon = 1e-10;
bool isTrue(double v) { return std::abs(v) > kEpsilon; }

// Arithmetic between numeric values, component by component, promoting as POV-Ray does: a float
// meets a vector as a vector of that float, a vector meets a colour as a colour.
template <typename Op>
Value arithmetic(const Value& a, const Value& b, Op op) {
    if (a.isFloat() && b.isFloat()) return Value(op(a.number(), b.number()));
    if (a.isColor() || b.isColor()) {
        const ColorValue x = a.asColor(), y = b.asColor();
        ColorValue result;
        for (int i = 0; i < 5; ++i) result.channels[i] = op(x.channels[i], y.channels[i]);
        return Value(result);
    }
    const int size = std::max(a.isVector() ? a.vector().size : 0, b.isVector() ? b.vector().size : 0);
    const VectorValue x = a.asVector(size), y = b.asVector(size);
    VectorValue result;
    result.size = size;
    for (int i = 0; i < size; ++i) result[i] = op(x[i], y[i]);
    return Value(result);
}

// The component that `.x`, `.red` and the like select, by the keyword that names it.
std::optional<int> componentIndex(Keyword keyword, bool ofColor) {
    switch (keyword) {
    case Keyword::X: case Keyword::U: case Keyword::Red: return 0;
    case Keyword::Y: case Keyword::V: case Keyword::Green: return 1;
    case Keyword::Z: case Keyword::Blue: return 2;
    case Keyword::T: case Keyword::Filter: return 3;
    case Keyword::Transmit: return ofColor ? 4 : 4;
    default: return std::nullopt;
    }
}

// The channel that `red`, `green`, `blue`, `filter` or `transmit` sets in a colour; -1 for other words.
int colorChannel(Keyword keyword) {
    switch (keyword) {
    case Keyword::Red: return 0;
    case Keyword::Green: return 1;
    case Keyword::Blue: return 2;
    case Keyword::Filter: return 3;
    case Keyword::Transmit: return 4;
    default: return -1;
    }
}

}  // namespace

bool Parser::parseCondition() {
    const SourceLocation where = peek().location;
    const Value v = parseExpression();
    if (!v.isFloat()) throw SceneError(where, "expected a float condition, found a " + v.kindName());
    return isTrue(v.number());
}

// POV-Ray takes '?:', '&', '|' and comparisons only inside parentheses: `#declare A = 1 < 2;` and
// `select(1 < 2, ...)` are errors there, and `<4 0 0> <0 0 4>` is two vectors, not a comparison.
Value Parser::parseExpression() {
    const ExpressionLevel level(*this);
    // Most expressions are a lone number (vector components, mesh data): the rules below would each
    // look for their operator in turn, where one look at what follows the number settles it. The
    // number is read as parsePrimary reads it, and any operator goes on through the same rules.
    if (peek().is(TokenKind::Number)) {
        Value number(peek().number);
        tokens_.skip();
        switch (peekOperator().kind) {
        case TokenKind::Dot: case TokenKind::Star: case TokenKind::Slash: case TokenKind::Plus: case TokenKind::Minus:
            return parseAdditiveFrom(parseMultiplicativeFrom(parsePostfixFrom(std::move(number))));
        default: return number;
        }
    }
    return parseAdditive();
}

Value Parser::parseConditional() {
    Value condition = parseLogical();
    if (!peekOperator().is(TokenKind::Question)) return condition;
    const Token question = takeRaw();
    if (!condition.isFloat()) throw SceneError(question.location, "the condition before '?' must be a float");
    Value whenTrue = parseConditional();
    expect(TokenKind::Colon, "in the conditional expression");
    Value whenFalse = parseConditional();
    if (whenTrue.isString() || whenFalse.isString())
        throw SceneError(question.location, "'?:' chooses between numbers, not strings");
    return isTrue(condition.number()) ? whenTrue : whenFalse;
}

// POV-Ray gives '&' and '|' one precedence, applied left to right: (1 | 0 & 0) is 0.
Value Parser::parseLogical() {
    Value left = parseComparison();
    for (;;) {
        const TokenKind kind = peekOperator().kind;
        if (kind != TokenKind::Ampersand && kind != TokenKind::Bar) return left;
        const Token op = takeRaw();
        const Value right = parseComparison();
        if (!left.isFloat() || !right.isFloat())
            throw SceneError(op.location, "'" + op.text + "' needs floats, not a " + left.kindName() + " and a " +
                                              right.kindName());
        left = kind == TokenKind::Ampersand ? truth(isTrue(left.number()) && isTrue(right.number()))
                                            : truth(isTrue(left.number()) || isTrue(right.number()));
    }
}

Value Parser::parseComparison() {
    Value left = parseAdditive();
    for (;;) {
        const TokenKind kind = peekOperator().kind;
        if (kind == TokenKind::RightAngle && insideVector_ > 0) return left;  // the '>' that closes < ... >
        if (kind != TokenKind::Equal && kind != TokenKind::NotEqual && kind != TokenKind::LeftAngle &&
            kind != TokenKind::RightAngle && kind != TokenKind::LessEqual && kind != TokenKind::GreaterEqual)
            return left;
        const Token op = takeRaw();
        const Value right = parseAdditive();
        if (left.isString() && right.isString()) {
            // Strings compare as strcmp compares them.
            const int order = left.string().compare(right.string());
            switch (kind) {
            case TokenKind::Equal: left = truth(order == 0); break;
            case TokenKind::NotEqual: left = truth(order != 0); break;
            case TokenKind::LeftAngle: left = truth(order < 0); break;
            case TokenKind::RightAngle: left = truth(order > 0); break;
            case TokenKind::LessEqual: left = truth(order <= 0); break;
            default: left = truth(order >= 0); break;
            }
            continue;
        }
        if (!left.isNumeric() || !right.isNumeric())
            throw SceneError(op.location, "'" + op.text + "' compares numbers, not a " + left.kindName() + " and a " +
                                              right.kindName());
        // Vectors compare component by component, giving a vector of 1s and 0s.
        switch (kind) {
        case TokenKind::Equal: left = arithmetic(left, right, [](double a, double b) { return double(std::abs(a - b) < kEpsilon); }); break;
        case TokenKind::NotEqual: left = arithmetic(left, right, [](double a, double b) { return double(std::abs(a - b) >= kEpsilon); }); break;
        case TokenKind::LeftAngle: left = arithmetic(left, right, [](double a, double b) { return double(a < b); }); break;
        case TokenKind::RightAngle: left = arithmetic(left, right, [](double a, double b) { return double(a > b); }); break;
        case TokenKind::LessEqual: left = arithmetic(left, right, [](double a, double b) { return double(a <= b); }); break;
        default: left = arithmetic(left, right, [](double a, double b) { return double(a >= b); }); break;
        }
    }
}

Value Parser::parseAdditive() { return parseAdditiveFrom(parseMultiplicative()); }

Value Parser::parseAdditiveFrom(Value first) {
    Value left = std::move(first);
    for (;;) {
        const TokenKind kind = peekOperator().kind;
        if (kind != TokenKind::Plus && kind != TokenKind::Minus) return left;
        const Token op = takeRaw();
        const Value right = parseMultiplicative();
        if (!left.isNumeric() || !right.isNumeric())
            throw SceneError(op.location, "cannot apply '" + op.text + "' to a " + left.kindName() + " and a " +
                                              right.kindName());
        left = kind == TokenKind::Plus ? arithmetic(left, right, [](double a, double b) { return a + b; })
                                       : arithmetic(left, right, [](double a, double b) { return a - b; });
    }
}

Value Parser::parseMultiplicative() { return parseMultiplicativeFrom(parseUnary()); }

Value Parser::parseMultiplicativeFrom(Value first) {
    Value left = std::move(first);
    for (;;) {
        const TokenKind kind = peekOperator().kind;
        if (kind != TokenKind::Star && kind != TokenKind::Slash) return left;
        const Token op = takeRaw();
        const Value right = parseUnary();
        if (!left.isNumeric() || !right.isNumeric())
            throw SceneError(op.location, "cannot apply '" + op.text + "' to a " + left.kindName() + " and a " +
                                              right.kindName());
        // POV-Ray lets a division by zero give infinity, with a warning.
        if (kind == TokenKind::Slash && right.isFloat() && right.number() == 0.0)
            warn(op.location, "division by zero");
        // Whatever the sign of the dividend, POV-Ray's division by zero gives +infinity.
        left = kind == TokenKind::Star ? arithmetic(left, right, [](double a, double b) { return a * b; })
                                       : arithmetic(left, right, [](double a, double b) {
                                             return b == 0.0 ? HUGE_VAL : a / b;
                                         });
    }
}

Value Parser::parseUnary() {
    const Token& token = peek();
    if (token.is(TokenKind::Minus) || token.is(TokenKind::Plus) || token.is(TokenKind::Bang)) {
        const Token op = take();
        const Value operand = parseUnary();
        if (!operand.isNumeric()) throw SceneError(op.location, "cannot apply '" + op.text + "' to a " + operand.kindName());
        if (op.is(TokenKind::Plus)) return operand;
        if (op.is(TokenKind::Bang)) return truth(!isTrue(operand.asVector()[0]));
        return arithmetic(Value(0.0), operand, [](double a, double b) { return a - b; });
    }
    return parsePostfix();
}

Value Parser::parsePostfix() { return parsePostfixFrom(parsePrimary()); }

Value Parser::parsePostfixFrom(Value first) {
    Value value = std::move(first);
    while (peekOperator().is(TokenKind::Dot)) {
        const Token dot = takeRaw();
        const Token member = take();
        if (!value.isNumeric()) throw SceneError(dot.location, "a " + value.kindName() + " has no components");
        if (member.is(Keyword::Gray)) {
            const ColorValue c = value.asColor();
            value = Value(c.channels[0] * 0.297 + c.channels[1] * 0.589 + c.channels[2] * 0.114);
            continue;
        }
        const auto index = member.is(TokenKind::Keyword) ? componentIndex(member.keyword, value.isColor()) : std::nullopt;
        if (!index) unexpected(member, "a component (.x .y .z .t .u .v .red .green .blue .filter .transmit .gray)");
        if (value.isColor()) {
            value = Value(value.color().channels[*index]);
        } else {
            const VectorValue v = value.asVector(value.isVector() ? value.vector().size : 3);
            if (*index >= v.size)
                throw SceneError(member.location, "a " + std::to_string(v.size) + "-component vector has no ." + member.text);
            value = Value(v[*index]);
        }
    }
    return value;
}

Value Parser::parsePrimary() {
    const Token& next = peek();
    switch (next.kind) {
    case TokenKind::Number: {
        const double number = next.number;
        tokens_.skip();
        return Value(number);
    }
    case TokenKind::String: return Value(take().text);
    case TokenKind::LeftParen: {
        take();
        const int savedInside = insideVector_;
        insideVector_ = 0;  // inside parentheses a '>' compares again
        const ExpressionLevel level(*this);
        Value inner = parseConditional();
        insideVector_ = savedInside;
        expect(TokenKind::RightParen, "to close the parenthesis");
        return inner;
    }
    case TokenKind::LeftAngle: return parseVectorLiteral();
    case TokenKind::Identifier: {
        const Token name = take();
        Value value = parseIdentifierValue(name);
        // A declared function followed by '(' is a call; alone it is the function (`#declare G = F;`).
        if (isFunction(value) && peekOperator().is(TokenKind::LeftParen)) return callFunction(name, value);
        if (isSpline(value) && peekOperator().is(TokenKind::LeftParen)) return callSpline(name, value);
        return value;
    }
    case TokenKind::Keyword: break;
    default: unexpected(next, "a number, vector, string or identifier");
    }

    const Keyword keyword = next.keyword;
    switch (keyword) {
    case Keyword::X: take(); return Value(VectorValue{{1, 0, 0, 0, 0}, 3});
    case Keyword::Y: take(); return Value(VectorValue{{0, 1, 0, 0, 0}, 3});
    case Keyword::Z: take(); return Value(VectorValue{{0, 0, 1, 0, 0}, 3});
    case Keyword::T: take(); return Value(VectorValue{{0, 0, 0, 1, 0}, 4});
    case Keyword::U: take(); return Value(VectorValue{{1, 0, 0, 0, 0}, 2});
    case Keyword::V: take(); return Value(VectorValue{{0, 1, 0, 0, 0}, 2});
    case Keyword::Pi: take(); return Value(M_PI);
    case Keyword::Tau: take(); return Value(2.0 * M_PI);
    case Keyword::True: case Keyword::Yes: case Keyword::On: take(); return Value(1.0);
    case Keyword::False: case Keyword::No: case Keyword::Off: take(); return Value(0.0);
    case Keyword::Clock: take(); return Value(options_.frame.clock);
    case Keyword::ClockDelta: take(); return Value(options_.frame.clockDelta);
    case Keyword::ClockOn: take(); return Value(options_.frame.clockOn ? 1.0 : 0.0);
    case Keyword::FrameNumber: take(); return Value(double(options_.frame.frameNumber));
    case Keyword::InitialFrame: take(); return Value(double(options_.frame.initialFrame));
    case Keyword::FinalFrame: take(); return Value(double(options_.frame.finalFrame));
    case Keyword::InitialClock: take(); return Value(options_.frame.initialClock);
    case Keyword::FinalClock: take(); return Value(options_.frame.finalClock);
    case Keyword::InputFileName: take(); return Value(options_.inputFileName);
    case Keyword::ImageWidth: take(); return Value(double(options_.imageWidth));
    case Keyword::ImageHeight: take(); return Value(double(options_.imageHeight));
    // Without #version, POV-Ray 3.7 reports 3.7 here although it parses as 3.62 would.
    case Keyword::Version: take(); return Value(versionGiven_ ? scene_.languageVersion : 3.7);
    case Keyword::Array: return parseArrayDeclaration();
    case Keyword::Vturbulence: {
        // vturbulence(LAMBDA, OMEGA, OCTAVES, POINT): the vector turbulence that warps use.
        const Token function = take();
        expect(TokenKind::LeftParen, "after vturbulence");
        TurbulenceParameters turbulence;
        turbulence.lambda = parseFloat();
        acceptComma();
        turbulence.omega = parseFloat();
        acceptComma();
        turbulence.octaves = povrayInt(parseFloat());
        acceptComma();
        const glm::dvec3 point = parseVector();
        expect(TokenKind::RightParen, "to close vturbulence()");
        (void)function;
        return Value(VectorValue::of(dturbulence(point, turbulence)));
    }
    case Keyword::Dimensions: case Keyword::DimensionSize: case Keyword::Defined: {
        const Token function = take();
        expect(TokenKind::LeftParen, ("after " + function.text).c_str());
        if (keyword == Keyword::Defined) {
            const Token name = takeRaw();
            expect(TokenKind::RightParen, "to close defined()");
            return truth(name.is(TokenKind::Identifier) && symbols_.lookup(name.text));
        }
        const Token name = take();
        if (!name.is(TokenKind::Identifier)) throw SceneError(name.location, function.text + " needs an array");
        const Value arrayValue = parseIdentifierValue(name, false);
        if (arrayValue.kind() != Value::Kind::Array) throw SceneError(name.location, function.text + " needs an array");
        const ArrayValue& array = *arrayValue.array();
        double result = double(array.dimensions.size());
        if (keyword == Keyword::DimensionSize) {
            expect(TokenKind::Comma, "after the array");
            const Token where = peek();
            const double dimension = parseFloat();
            if (dimension < 1 || dimension > double(array.dimensions.size()))
                throw SceneError(where.location, "the array has no dimension " + std::to_string(int(dimension)));
            result = array.dimensions[std::size_t(dimension) - 1];
        }
        expect(TokenKind::RightParen, ("to close " + function.text).c_str());
        return Value(result);
    }
    case Keyword::MinExtent: case Keyword::MaxExtent: case Keyword::Trace: case Keyword::Inside:
        return parseObjectQuery();
    default: break;
    }

    if (const BuiltinSignature* builtin = findBuiltin(keyword)) {
        const Token function = take();
        std::vector<Value> arguments;
        if (builtin->parenthesized) {
            expect(TokenKind::LeftParen, ("after " + function.text).c_str());
            while (!peek().is(TokenKind::RightParen)) {
                arguments.push_back(parseExpression());
                if (!peek().is(TokenKind::RightParen)) expect(TokenKind::Comma, "between arguments");
            }
            // Taken raw: what follows the call is operator position (see peekOperator).
            takeRaw();
        }
        Value result = callBuiltin(keyword, arguments, function.location, builtinContext_);
        for (auto& warning : builtinContext_.warnings) warnings_.push_back(std::move(warning));
        builtinContext_.warnings.clear();
        return result;
    }
    reject(take(), "a number, vector, string or identifier");
}

void Parser::setArrayElement(ArrayValue& array, std::size_t index, Value value, SourceLocation where) {
    if (array.elementKind && *array.elementKind != value.kind())
        throw SceneError(where, "this array holds " + std::string(array.elementKind == Value::Kind::Float ? "float" : "other") +
                                    " values, not a " + value.kindName());
    array.elementKind = value.kind();
    array.elements[index] = std::move(value);
}

Value Parser::parseIdentifierValue(const Token& name, bool copyArrays) {
    const Symbol* symbol = symbols_.lookup(name.text);
    if (!symbol || !symbol->value) undeclared(name);
    // Held by value: the element's index expressions may run macros that #undef or redeclare it.
    Value value = *symbol->value;
    // Subscripts select elements, through arrays of arrays too: A[i][j], Outer[1][2]. The '[' must
    // follow the name itself, as POV-Ray's tokenizer sees it: a macro ending in `A` returns its array
    // A, and `Macro()[1]` is an error.
    while (value.kind() == Value::Kind::Array && peekRaw().is(TokenKind::LeftBracket)) {
        const std::shared_ptr<ArrayValue> array = value.array();
        std::size_t index = 0;
        for (std::size_t d = 0; d < array->dimensions.size(); ++d) {
            expect(TokenKind::LeftBracket, "for the next array index");
            const SourceLocation subscript = peek().location;
            const double i = std::floor(parseFloat() + 1e-9);
            expect(TokenKind::RightBracket, "to close the array index");
            if (i < 0 || i >= array->dimensions[d])
                throw SceneError(subscript, "array index " + std::to_string(long(i)) + " is out of range 0 to " +
                                                std::to_string(array->dimensions[d] - 1));
            index = index * array->dimensions[d] + std::size_t(i);
        }
        if (!array->elements[index])
            throw SceneError(name.location, "element of array '" + name.text + "' is not initialised");
        value = *array->elements[index];
    }
    // A whole array is a value: `#declare B = A;` copies it.
    if (value.kind() == Value::Kind::Array && copyArrays) return Value(std::make_shared<ArrayValue>(*value.array()));
    return value;
}

Value Parser::parseArrayDeclaration() {
    take();
    std::vector<int> sizes;
    // Looked at raw: `#declare A = array[10]` may end without ';' before the next directive.
    while (peekOperator().is(TokenKind::LeftBracket)) {
        const Token open = take();
        const double size = parseFloat();
        expect(TokenKind::RightBracket, "to close the array size");
        if (size < 1) throw SceneError(open.location, "an array dimension must be at least 1");
        sizes.push_back(int(size));
    }
    if (sizes.empty()) unexpected(peek(), "'[' and the array's size");
    auto array = std::make_shared<ArrayValue>(sizes);
    if (peekOperator().is(TokenKind::LeftBrace)) {
        // Nested braces, one level per dimension, each with exactly that dimension's count.
        std::size_t next = 0;
        std::function<void(std::size_t)> fill = [&](std::size_t dimension) {
            const Token open = expect(TokenKind::LeftBrace, "to start the array's initialiser");
            for (int i = 0; i < sizes[dimension]; ++i) {
                if (dimension + 1 < sizes.size()) fill(dimension + 1);
                else {
                    const SourceLocation where = peek().location;
                    setArrayElement(*array, next++, parseRValue(), where);
                }
                // POV-Ray's commas are optional here, as almost everywhere: {"Agate" "Boxed"} is two elements.
                if (i + 1 < sizes[dimension]) accept(TokenKind::Comma);
            }
            accept(TokenKind::Comma);
            if (!peek().is(TokenKind::RightBrace))
                throw SceneError(peek().location, "too many elements in the array initialiser (this dimension has " +
                                                      std::to_string(sizes[dimension]) + ")");
            take();
            (void)open;
        };
        fill(0);
    }
    return Value(array);
}

Value Parser::parseVectorLiteral() {
    const SourceLocation open = peek().location;
    skip();
    // Read straight into the vector: it holds 5, and past that the components are only counted, for
    // the message.
    VectorValue v;
    std::size_t count = 0;
    ++insideVector_;
    for (;;) {
        const SourceLocation where = peek().location;
        const Value component = parseExpression();
        if (!component.isFloat()) throw SceneError(where, "a vector's components must be floats");
        if (count < 5) v[int(count)] = component.number();
        ++count;
        // POV-Ray lets the commas go: <0 20 0> is <0, 20, 0>; and a last comma is harmless: <1, 2, 3,>.
        if (accept(TokenKind::Comma)) {
            if (peek().is(TokenKind::RightAngle)) break;
            continue;
        }
        if (peek().is(TokenKind::RightAngle) || count >= 5) break;
    }
    --insideVector_;
    expect(TokenKind::RightAngle, "to close the vector");
    if (count < 2 || count > 5)
        throw SceneError(open, "a vector has 2 to 5 components, this one has " + std::to_string(count));
    v.size = int(count);
    return Value(v);
}

// COLOR: [color] ( rgb V | rgbf V | rgbt V | rgbft V | srgb... | EXPRESSION ) [red F] [green F] ...
ColorValue Parser::parseColorBody() {
    accept(Keyword::Color) || accept(Keyword::Colour);
    ColorValue color;
    bool any = false;
    for (;;) {
        const Token& token = peek();
        if (!token.is(TokenKind::Keyword)) break;
        const Keyword keyword = token.keyword;
        const bool isSrgb = keyword == Keyword::Srgb || keyword == Keyword::Srgbf || keyword == Keyword::Srgbt ||
                            keyword == Keyword::Srgbft;
        int components = 0;  // how many the keyword reads: 3 rgb, 4 rgbf/rgbt, 5 rgbft
        switch (keyword) {
        case Keyword::Rgb: case Keyword::Srgb: components = 3; break;
        case Keyword::Rgbf: case Keyword::Rgbt: case Keyword::Srgbf: case Keyword::Srgbt: components = 4; break;
        case Keyword::Rgbft: case Keyword::Srgbft: components = 5; break;
        default: break;
        }
        if (components > 0) {
            // A second rgb... starts the next colour: `checker rgb 1 rgb 0.5` is two (found by experiment).
            if (any) break;
            take();
            const VectorValue v = parseExpression().asVector(components);
            for (int i = 0; i < 3; ++i) color.channels[i] = v[i];
            if (keyword == Keyword::Rgbf || keyword == Keyword::Srgbf) color.channels[3] = v[3];
            if (keyword == Keyword::Rgbt || keyword == Keyword::Srgbt) color.channels[4] = v[3];
            if (keyword == Keyword::Rgbft || keyword == Keyword::Srgbft) color.channels[3] = v[3], color.channels[4] = v[4];
            if (isSrgb) {
                // sRGB-encoded values, decoded to the linear values POV-Ray works in.
                for (int i = 0; i < 3; ++i) {
                    const double c = color.channels[i];
                    color.channels[i] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
                }
            }
            any = true;
            continue;
        }
        const int channel = colorChannel(keyword);
        if (channel >= 0) {
            take();
            color.channels[channel] = parseFloat();
            any = true;
            continue;
        }
        if (keyword == Keyword::Gray) {
            take();
            const double g = parseFloat();
            color.channels[0] = color.channels[1] = color.channels[2] = g;
            any = true;
            continue;
        }
        break;
    }
    if (any) return color;
    // A colour expression: an identifier, a vector, a float; modifiers such as `filter 0.5` may follow.
    color = parseExpression().asColor();
    for (;;) {
        const Token& token = peekOperator();
        const int channel = token.is(TokenKind::Keyword) ? colorChannel(token.keyword) : -1;
        if (channel < 0) return color;
        takeRaw();
        color.channels[channel] = parseFloat();
    }
}

Color Parser::parseColor() { return parseColorBody().toColor(); }

double Parser::parseFloat() {
    const SourceLocation where = peek().location;
    const Value v = parseExpression();
    if (!v.isFloat()) throw SceneError(where, "expected a float, found a " + v.kindName());
    return v.number();
}

glm::dvec3 Parser::parseVector() {
    const SourceLocation where = peek().location;
    const Value v = parseExpression();
    if (!v.isNumeric()) throw SceneError(where, "expected a vector, found a " + v.kindName());
    return v.asVector(3).xyz();
}

std::string Parser::parseString() {
    const SourceLocation where = peek().location;
    const Value v = parseExpression();
    if (!v.isString()) throw SceneError(where, "expected a string, found a " + v.kindName());
    return v.string();
}

namespace {

// Hits closer than this to trace()'s starting point are the surface it starts on.
constexpr double kTraceMinimumDistance = 1e-6;

// POV-Ray's patch objects have no inside: inside() refuses them, and any CSG holding one.
bool isPatch(const SceneObject& object) {
    if (const auto* csg = std::get_if<Csg>(&object.shape))
        return std::any_of(csg->children.begin(), csg->children.end(), isPatch);
    if (const auto* mesh = std::get_if<Mesh>(&object.shape)) return !mesh->insideVector;
    return std::holds_alternative<Triangle>(object.shape) || std::holds_alternative<SmoothTriangle>(object.shape) ||
           std::holds_alternative<Polygon>(object.shape) || std::holds_alternative<BicubicPatch>(object.shape);
}

}  // namespace

// min_extent(OBJECT), max_extent(OBJECT), trace(OBJECT, START, DIRECTION [, NORMAL]), inside(OBJECT, POINT):
// the object is a declared identifier (an element of an array of objects as well), never an inline one.
Value Parser::parseObjectQuery() {
    const Token function = take();
    expect(TokenKind::LeftParen, ("after " + function.text).c_str());
    const Token name = take();
    if (!name.is(TokenKind::Identifier)) unexpected(name, "an object identifier");
    const Value objectValue = parseIdentifierValue(name, false);
    const SceneObject* object =
        objectValue.kind() == Value::Kind::Thing ? std::get_if<SceneObject>(&objectValue.thing()->thing) : nullptr;
    if (!object) throw SceneError(name.location, "Object identifier expected.");
    Value result;
    switch (function.keyword) {
    case Keyword::MinExtent:
    case Keyword::MaxExtent: {
        const BoundingBox box = bounds(*object);
        result = Value(VectorValue::of(function.is(Keyword::MinExtent) ? box.minimum : box.maximum));
        break;
    }
    case Keyword::Inside: {
        if (isPatch(*object)) throw SceneError(name.location, "Solid object identifier expected.");
        expect(TokenKind::Comma, "after the object");
        result = Value(inside(*object, parseVector()) ? 1.0 : 0.0);
        break;
    }
    default: {
        expect(TokenKind::Comma, "after the object");
        const glm::dvec3 start = parseVector();
        expect(TokenKind::Comma, "after the starting point");
        glm::dvec3 direction = parseVector();
        // As POV-Ray: a unit direction, so that the minimum distance and an isosurface's accuracy are
        // lengths in the scene.
        if (const double length = glm::length(direction); length > 0) direction /= length;
        // A miss gives <0,0,0>, and sets the normal to <0,0,0> too.
        glm::dvec3 point(0.0), normal(0.0);
        if (const auto hit = nearestHit(*object, Ray{start, direction}, kTraceMinimumDistance, INFINITY)) {
            point = start + hit->distance * direction;
            normal = hit->normal;
        }
        if (accept(TokenKind::Comma)) {
            const Token normalName = take();
            const SymbolSlot slot = normalName.is(TokenKind::Identifier) ? symbols_.find(normalName.text) : nullptr;
            if (!slot || !slot->defined()) unexpected(normalName, "the name of a declared vector for the normal");
            slot->value = Value(VectorValue::of(normal));
        }
        result = Value(VectorValue::of(point));
        if (!fullyIntersectable(*object)) notRendered(function.location, "trace() through " + shapeName(object->shape));
        break;
    }
    }
    expect(TokenKind::RightParen, ("to close " + function.text).c_str());
    return result;
}

}  // namespace povtrace
