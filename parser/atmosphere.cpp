// fog, rainbow and sky_sphere: POV-Ray 3.7's rules (Parse_Fog, Parse_Rainbow, Parse_Skysphere), item
// by item, with its warnings, its errors and the values it derives once the block is closed.

#include "parser/lookup.h"
#include "parser/parser.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

// `KEYWORD { Name ...`: the declared T that a block may start from.
template <typename T>
std::optional<T> copyOfDeclared(const Symbol* symbol) {
    if (const T* thing = declared<T>(symbol)) return *thing;
    return std::nullopt;
}

glm::dvec3 transformDirection(const Transform& transform, const glm::dvec3& v) {
    return glm::dvec3(transform.matrix * glm::dvec4(v, 0.0));
}

}  // namespace

bool Parser::nextIsColor() {
    const Token& token = peek();
    if (token.is(TokenKind::Keyword)) return beginsColor(token.keyword);
    if (!token.is(TokenKind::Identifier)) return false;
    const Symbol* symbol = symbols_.lookup(token.text);
    return symbol && symbol->value && symbol->value->isColor();
}

Fog Parser::parseFog() {
    take();
    expect(TokenKind::LeftBrace, "after 'fog'");
    Fog fog;
    if (peek().is(TokenKind::Identifier)) {
        if (auto base = copyOfDeclared<Fog>(symbols_.lookup(peek().text))) {
            take();
            fog = std::move(*base);
        }
    }
    for (;;) {
        if (nextIsColor()) {
            // POV-Ray's fog (alone) reads `color color White` as `color White`; ASE writes it so.
            while (peek().is(Keyword::Color) || peek().is(Keyword::Colour)) take();
            fog.color = parseColor();
            continue;
        }
        if (nextIsFloat()) {
            warn(peek().location, "Should use distance keyword.");
            fog.distance = parseFloat();
            continue;
        }
        const Token token = peek();
        if (!token.is(TokenKind::Keyword)) break;
        if (token.is(Keyword::Translate)) {
            take();
            parseVector();
            warn(token.location, "A fog's up vector can't be translated.");
            continue;
        }
        Transform step;
        if (parseTransformItem(step)) {
            fog.up = transformDirection(step, fog.up);
            continue;
        }
        if (!parseFogItem(fog)) break;
    }
    expect(TokenKind::RightBrace, "to close the fog");
    fog.up = glm::normalize(fog.up);
    return fog;
}

// The fog items that start with a keyword of their own; false if the next token is none of them.
bool Parser::parseFogItem(Fog& fog) {
    auto turbulence = [&]() -> Turbulence& {
        if (!fog.turbulence) fog.turbulence = Turbulence{};
        return *fog.turbulence;
    };
    const Token& token = peek();
    if (!token.is(TokenKind::Keyword)) return false;
    switch (token.keyword) {
    case Keyword::Distance: take(); fog.distance = parseFloat(); return true;
    case Keyword::FogType: {
        take();
        const Token where = peek();
        fog.type = int(parseFloat());
        if (fog.type < 1 || fog.type > 2) warn(where.location, "Unknown fog type.");
        return true;
    }
    case Keyword::FogAlt: take(); fog.altitude = parseFloat(); return true;
    case Keyword::FogOffset: take(); fog.offset = parseFloat(); return true;
    case Keyword::TurbDepth: take(); fog.turbulenceDepth = parseFloat(); return true;
    case Keyword::Up: take(); fog.up = parseVector(); return true;
    case Keyword::Turbulence: take(); turbulence().amount = parseVector(); return true;
    case Keyword::Octaves: take(); turbulence().octaves = std::clamp(int(parseFloat()), 1, 10); return true;
    case Keyword::Omega: take(); turbulence().omega = parseFloat(); return true;
    case Keyword::Lambda: take(); turbulence().lambda = parseFloat(); return true;
    default: return false;
    }
}

Rainbow Parser::parseRainbow() {
    take();
    expect(TokenKind::LeftBrace, "after 'rainbow'");
    Rainbow rainbow;
    // Before the derived values are worked out: as written, in degrees.
    double angle = 0.0, width = 0.0;
    glm::dvec3 direction{0.0};
    if (peek().is(TokenKind::Identifier)) {
        if (auto base = copyOfDeclared<Rainbow>(symbols_.lookup(peek().text))) {
            take();
            rainbow = std::move(*base);
            // POV-Ray works a copy's derived values out once more from the derived values themselves:
            // its radians are taken for degrees and lose half the width again.
            angle = rainbow.angle;
            width = rainbow.width;
            direction = rainbow.direction;
        }
    }
    bool arcGiven = false, falloffGiven = false;
    // arc_angle and falloff_angle: 0 to 360 degrees, kept as half the angle in radians.
    auto halfAngle = [&](const char* message) {
        const Token where = peek();
        const double degrees = parseFloat();
        if (degrees < 0.0 || degrees > 360.0) throw SceneError(where.location, message);
        return degrees * std::numbers::pi / 360.0;
    };
    auto item = [&]() {
        const Token& token = peek();
        if (!token.is(TokenKind::Keyword)) return false;
        switch (token.keyword) {
        case Keyword::Angle: take(); angle = parseFloat(); return true;
        case Keyword::Direction: take(); direction = parseVector(); return true;
        case Keyword::ColorMap: case Keyword::ColourMap: {
            Pigment pigment;
            pigment.pattern = makePattern(PatternKind::Gradient);
            pigment.pattern.parameters.edit().gradient = {1.0, 0.0, 0.0};
            pigment.map = parseColorMap();
            rainbow.pigment = std::move(pigment);
            return true;
        }
        case Keyword::Distance: take(); rainbow.distance = parseFloat(); return true;
        case Keyword::Jitter: take(); rainbow.jitter = parseFloat(); return true;
        case Keyword::Width: take(); width = parseFloat(); return true;
        case Keyword::Up: take(); rainbow.up = parseVector(); return true;
        case Keyword::FalloffAngle:
            take();
            falloffGiven = true;
            rainbow.falloffAngle = halfAngle("Illegal falloff angle in rainbow (Use value from 0 to 360 degrees).");
            return true;
        case Keyword::ArcAngle:
            take();
            arcGiven = true;
            rainbow.arcAngle = halfAngle("Illegal arc angle in rainbow (Use value from 0 to 360 degrees).");
            return true;
        default: return false;
        }
    };
    while (item()) {}
    const Token close = expect(TokenKind::RightBrace, "to close the rainbow");
    auto fail = [&](const char* message) { throw SceneError(close.location, message); };
    if (arcGiven && !falloffGiven) rainbow.falloffAngle = rainbow.arcAngle;
    if (rainbow.arcAngle < rainbow.falloffAngle) fail("Arc angle is smaller than falloff angle in rainbow.");
    rainbow.falloffWidth = rainbow.arcAngle - rainbow.falloffAngle;
    if (std::fabs(glm::dot(direction, direction)) < kEpsilon) fail("Rainbow's direction vector is zero.");
    if (std::fabs(glm::dot(rainbow.up, rainbow.up)) < kEpsilon) fail("Rainbow's up vector is zero.");
    rainbow.direction = glm::normalize(direction);
    rainbow.up = glm::normalize(rainbow.up);
    if (std::fabs(1.0 - std::fabs(glm::dot(rainbow.up, rainbow.direction))) < kEpsilon)
        fail("Rainbow's up and direction vector are co-linear.");
    // Up made perpendicular to the direction, through the right vector.
    rainbow.right = glm::normalize(glm::cross(rainbow.up, rainbow.direction));
    rainbow.up = glm::normalize(glm::cross(rainbow.direction, rainbow.right));
    rainbow.angle = (angle - 0.5 * width) * std::numbers::pi / 180.0;
    rainbow.width = width * std::numbers::pi / 180.0;
    return rainbow;
}

SkySphere Parser::parseSkySphere() {
    take();
    expect(TokenKind::LeftBrace, "after 'sky_sphere'");
    SkySphere sky;
    if (peek().is(TokenKind::Identifier)) {
        if (auto base = copyOfDeclared<SkySphere>(symbols_.lookup(peek().text))) {
            take();
            sky = std::move(*base);
        }
    }
    for (;;) {
        if (parseTransformItem(sky.transform)) continue;
        const Token& token = peek();
        if (token.is(Keyword::Pigment)) {
            // Each pigment starts from POV-Ray's default pigment, not from #default's.
            Pigment pigment;
            parsePigment(pigment);
            sky.pigments.push_back(std::move(pigment));
        } else if (token.is(Keyword::Emission)) {
            take();
            sky.emission = parseColor().rgb;
        } else {
            break;
        }
    }
    const Token close = expect(TokenKind::RightBrace, "to close the sky_sphere");
    if (sky.pigments.empty()) throw SceneError(close.location, "Empty sky_sphere statement.");
    return sky;
}

// The statements: each fog and rainbow adds one; a second sky_sphere replaces the first.
void Parser::addAtmosphere(const Token keyword) {
    switch (keyword.keyword) {
    case Keyword::Fog:
        scene_.fogs.push_back(parseFog());
        break;
    case Keyword::Rainbow:
        scene_.rainbows.push_back(parseRainbow());
        break;
    default: {
        SkySphere sky = parseSkySphere();
        if (scene_.skySphere) warn(keyword.location, "Only one sky-sphere allowed (last one will be used).");
        scene_.skySphere = std::move(sky);
        break;
    }
    }
}

}  // namespace povtrace
