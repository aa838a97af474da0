// Expressions: floats, vectors and colours with POV-Ray's promotion of floats to vectors.

#include "parser/parser.h"

#include <cmath>
#include <vector>

namespace povtrace {

namespace {

Value combine(const Value& a, const Value& b, double (*op)(double, double)) {
    if (a.kind == Value::Kind::Float && b.kind == Value::Kind::Float) return Value::fromFloat(op(a.number, b.number));
    if (a.kind == Value::Kind::Color || b.kind == Value::Kind::Color) {
        Color c;
        c.rgb = {op(a.color.rgb.r, b.color.rgb.r), op(a.color.rgb.g, b.color.rgb.g), op(a.color.rgb.b, b.color.rgb.b)};
        c.filter = op(a.color.filter, b.color.filter);
        c.transmit = op(a.color.transmit, b.color.transmit);
        return Value::fromColor(c);
    }
    return Value::fromVector({op(a.vector.x, b.vector.x), op(a.vector.y, b.vector.y), op(a.vector.z, b.vector.z)});
}

double add(double a, double b) { return a + b; }
double subtract(double a, double b) { return a - b; }
double multiply(double a, double b) { return a * b; }
double divide(double a, double b) { return a / b; }

}  // namespace

Value Parser::parseExpression() { return parseAdditive(); }

Value Parser::parseAdditive() {
    Value left = parseMultiplicative();
    for (;;) {
        if (accept(TokenKind::Plus)) left = combine(left, parseMultiplicative(), add);
        else if (accept(TokenKind::Minus)) left = combine(left, parseMultiplicative(), subtract);
        else return left;
    }
}

Value Parser::parseMultiplicative() {
    Value left = parseUnary();
    for (;;) {
        if (accept(TokenKind::Star)) {
            left = combine(left, parseUnary(), multiply);
        } else if (peek().is(TokenKind::Slash)) {
            const Token slash = take();
            const Value right = parseUnary();
            if (right.kind == Value::Kind::Float && right.number == 0)
                throw SceneError(slash.location, "division by zero");
            left = combine(left, right, divide);
        } else {
            return left;
        }
    }
}

Value Parser::parseUnary() {
    if (accept(TokenKind::Minus)) return combine(Value::fromFloat(0), parseUnary(), subtract);
    if (accept(TokenKind::Plus)) return parseUnary();
    return parsePrimary();
}

Value Parser::parsePrimary() {
    const Token token = take();
    switch (token.kind) {
    case TokenKind::Number: return Value::fromFloat(token.number);
    case TokenKind::LeftParen: {
        Value inner = parseExpression();
        expect(TokenKind::RightParen, "to close the parenthesis");
        return inner;
    }
    case TokenKind::LeftAngle: tokens_.unget(token); return parseVectorLiteral();
    case TokenKind::Identifier: {
        const auto found = symbols_.find(token.text);
        if (found == symbols_.end()) throw SceneError(token.location, "undeclared identifier '" + token.text + "'");
        return found->second;
    }
    case TokenKind::Keyword:
        switch (token.keyword) {
        case Keyword::X: return Value::fromVector({1, 0, 0});
        case Keyword::Y: return Value::fromVector({0, 1, 0});
        case Keyword::Z: return Value::fromVector({0, 0, 1});
        case Keyword::Pi: return Value::fromFloat(M_PI);
        case Keyword::Clock: return symbols_.at("clock");
        case Keyword::ImageWidth: return Value::fromFloat(imageWidth_);
        case Keyword::ImageHeight: return Value::fromFloat(imageHeight_);
        case Keyword::Color:
        case Keyword::Colour:
        case Keyword::Rgb:
        case Keyword::Rgbf:
        case Keyword::Rgbt:
        case Keyword::Rgbft:
        case Keyword::Red:
        case Keyword::Green:
        case Keyword::Blue:
        case Keyword::Filter:
        case Keyword::Transmit: tokens_.unget(token); return Value::fromColor(parseColor());
        default: break;
        }
        reject(token, "a number, vector or identifier");
    default: unexpected(token, "a number, vector or identifier");
    }
}

Value Parser::parseVectorLiteral() {
    const Token open = expect(TokenKind::LeftAngle, "to start a vector");
    std::vector<double> components;
    do {
        // Inside < >, a '>' ends the vector rather than comparing, so parse below comparisons.
        components.push_back(parseAdditive().number);
    } while (accept(TokenKind::Comma));
    expect(TokenKind::RightAngle, "to close the vector");
    switch (components.size()) {
    case 3: return Value::fromVector({components[0], components[1], components[2]});
    case 4:
    case 5: {
        Color c{{components[0], components[1], components[2]}, components[3], components.size() == 5 ? components[4] : 0};
        Value v = Value::fromColor(c);
        v.kind = Value::Kind::Vector;
        return v;
    }
    default:
        throw SceneError(open.location, "a vector needs 3 to 5 components, this one has " +
                                            std::to_string(components.size()));
    }
}

// color [rgb <r,g,b> | rgbf <..> | rgbt <..> | rgbft <..> | expression] [red f] [green f] [blue f] ...
Color Parser::parseColor() {
    accept(Keyword::Color) || accept(Keyword::Colour);
    Color color;
    bool any = false;
    for (;;) {
        const Token& token = peek();
        if (!token.is(TokenKind::Keyword)) {
            if (any) return color;
            break;
        }
        const Keyword keyword = token.keyword;
        if (keyword == Keyword::Rgb || keyword == Keyword::Rgbf || keyword == Keyword::Rgbt || keyword == Keyword::Rgbft) {
            take();
            const Value v = parseExpression();
            color.rgb = v.vector;
            if (keyword == Keyword::Rgbf) color.filter = v.color.filter;
            if (keyword == Keyword::Rgbt) color.transmit = v.color.filter;  // the 4th component
            if (keyword == Keyword::Rgbft) {
                color.filter = v.color.filter;
                color.transmit = v.color.transmit;
            }
        } else if (keyword == Keyword::Red) {
            take();
            color.rgb.r = parseFloat();
        } else if (keyword == Keyword::Green) {
            take();
            color.rgb.g = parseFloat();
        } else if (keyword == Keyword::Blue) {
            take();
            color.rgb.b = parseFloat();
        } else if (keyword == Keyword::Filter) {
            take();
            color.filter = parseFloat();
        } else if (keyword == Keyword::Transmit) {
            take();
            color.transmit = parseFloat();
        } else {
            if (any) return color;
            break;
        }
        any = true;
    }
    return parseExpression().color;
}

double Parser::parseFloat() {
    const Token& first = peek();
    const SourceLocation where = first.location;
    const Value v = parseExpression();
    if (v.kind != Value::Kind::Float) throw SceneError(where, "expected a float, found a vector or colour");
    return v.number;
}

glm::dvec3 Parser::parseVector() { return parseExpression().vector; }

}  // namespace povtrace
