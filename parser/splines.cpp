// Splines in the scene language: `spline { ... }` declarations and copies, and calls S(t) and
// S(t, KIND) in expressions.
//
// SPLINE: spline '{' [SPLINE_IDENTIFIER] [KIND] { KEY [','] VALUE [','] } '}'
// KIND:   linear_spline | quadratic_spline | cubic_spline | natural_spline
// A VALUE is a float or a vector of 2 to 5 components. POV-Ray reads them all into one buffer, so a
// value sets only its own components and keeps the rest from the value before: a float sets the
// first two, `<1, 2>` after `<1, 2, 3>` is <1, 2, 3>. Found by experiment against POV-Ray 3.7.

#include "parser/parser.h"
#include "scene/spline.h"

#include <optional>

namespace povtrace {

namespace {

std::optional<SplineKind> splineKind(const Token& token) {
    if (!token.is(TokenKind::Keyword)) return std::nullopt;
    switch (token.keyword) {
    case Keyword::LinearSpline: return SplineKind::Linear;
    case Keyword::QuadraticSpline: return SplineKind::Quadratic;
    case Keyword::CubicSpline: return SplineKind::Cubic;
    case Keyword::NaturalSpline: return SplineKind::Natural;
    default: return std::nullopt;
    }
}

}  // namespace

std::shared_ptr<const Spline> Parser::parseSpline() {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, "after 'spline'");
    auto spline = std::make_shared<Spline>();
    // A spline identifier first copies that spline; any other identifier starts the first key.
    if (peek().is(TokenKind::Identifier)) {
        const Symbol* symbol = symbols_.lookup(peek().text);
        if (symbol && symbol->value && isSpline(*symbol->value)) {
            take();
            *spline = *std::get<std::shared_ptr<const Spline>>(symbol->value->thing()->thing);
        }
    }
    if (const auto kind = splineKind(peek())) {
        take();
        spline->kind = *kind;
    }
    Spline::Value buffer{};
    while (!peek().is(TokenKind::RightBrace)) {
        const double key = parseFloat();
        acceptComma();
        const SourceLocation where = peek().location;
        const Value value = parseExpression();
        if (value.isFloat()) {
            buffer[0] = buffer[1] = value.number();
        } else if (value.isVector()) {
            const VectorValue& v = value.vector();
            for (int i = 0; i < v.size; ++i) buffer[std::size_t(i)] = v[i];
            spline->size = std::max(spline->size, v.size);
        } else {
            throw SceneError(where, "a spline's values are floats or vectors, not a " + value.kindName());
        }
        spline->insert(key, buffer);
        acceptComma();
    }
    const Token close = take();
    if (spline->entries().empty()) throw SceneError(close.location, "a spline must have at least one entry");
    (void)keyword;
    spline->prepare();
    return spline;
}

bool Parser::isSpline(const Value& value) {
    return value.kind() == Value::Kind::Thing &&
           std::holds_alternative<std::shared_ptr<const Spline>>(value.thing()->thing);
}

// CALL: NAME '(' T [',' KIND] ')'
Value Parser::callSpline(const Token& name, const Value& value) {
    const Spline& spline = *std::get<std::shared_ptr<const Spline>>(value.thing()->thing);
    expect(TokenKind::LeftParen, ("to evaluate the spline '" + name.text + "'").c_str());
    const double t = parseFloat();
    SplineKind kind = spline.kind;
    if (accept(TokenKind::Comma)) {
        const Token token = take();
        const auto given = splineKind(token);
        if (!given) unexpected(token, "a spline kind (linear_spline, quadratic_spline, cubic_spline, natural_spline)");
        kind = *given;
    }
    // Taken raw: what follows the call is operator position (see peekOperator).
    if (!peekOperator().is(TokenKind::RightParen)) expect(TokenKind::RightParen, "to close the spline call");
    takeRaw();
    const Spline::Value v = spline.evaluate(t, kind);
    VectorValue result;
    result.size = spline.size;
    for (int i = 0; i < result.size; ++i) result[i] = v[std::size_t(i)];
    return Value(result);
}

}  // namespace povtrace
