#include "parser/parser.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <optional>

namespace povtrace {

ParseResult parseScene(SourceManager& sources, FileId file, const ParseOptions& options) {
    return Parser(sources, file, options).run();
}

Parser::Parser(SourceManager& sources, FileId file, const ParseOptions& options)
    : tokens_(sources, file, options.libraryPaths),
      imageWidth_(options.imageWidth),
      imageHeight_(options.imageHeight) {
    for (const auto& [name, number] : options.declarations) symbols_[name] = Value::fromFloat(number);
    symbols_["clock"] = Value::fromFloat(options.clock);
}

ParseResult Parser::run() {
    while (!peek().is(TokenKind::EndOfFile)) parseStatement();
    return {std::move(scene_), std::move(warnings_)};
}

// ---------------------------------------------------------------------------------------------------
// Token helpers

bool Parser::accept(TokenKind kind) {
    if (!peek().is(kind)) return false;
    take();
    return true;
}

bool Parser::accept(Keyword keyword) {
    if (!peek().is(keyword)) return false;
    take();
    return true;
}

Token Parser::expect(TokenKind kind, const char* context) {
    if (!peek().is(kind)) {
        std::string what = "'";
        what += spelling(kind);
        what += "' ";
        what += context;
        unexpected(peek(), what);
    }
    return take();
}

void Parser::unexpected(const Token& token, const std::string& expected) {
    throw SceneError(token.location, "expected " + expected + ", found " + describe(token));
}

namespace {

// The keywords that begin a statement in POV-Ray's grammar: objects, lights, atmospheric effects.
bool beginsStatement(Keyword keyword) {
    switch (keyword) {
    case Keyword::BicubicPatch: case Keyword::Blob: case Keyword::Box: case Keyword::Cone:
    case Keyword::Cubic: case Keyword::Cylinder: case Keyword::Difference: case Keyword::Disc:
    case Keyword::Fog: case Keyword::HeightField: case Keyword::Intersection: case Keyword::Isosurface:
    case Keyword::JuliaFractal: case Keyword::Lathe: case Keyword::LightGroup:
    case Keyword::LightSource: case Keyword::Media: case Keyword::Merge: case Keyword::Mesh:
    case Keyword::Mesh2: case Keyword::Object: case Keyword::Ovus: case Keyword::Parametric:
    case Keyword::Plane: case Keyword::Poly: case Keyword::Polygon: case Keyword::Polynomial:
    case Keyword::Prism: case Keyword::Quadric: case Keyword::Quartic: case Keyword::Rainbow:
    case Keyword::SkySphere: case Keyword::SmoothTriangle: case Keyword::Sor: case Keyword::Sphere:
    case Keyword::SphereSweep: case Keyword::Superellipsoid: case Keyword::Text: case Keyword::Torus:
    case Keyword::Triangle: case Keyword::Union: case Keyword::Camera: case Keyword::Background:
    case Keyword::GlobalSettings:
        return true;
    default: return false;
    }
}

}  // namespace

void Parser::reject(const Token& token, const std::string& expected) {
    if (token.is(TokenKind::Keyword) && !beginsStatement(token.keyword))
        throw SceneError(token.location, "'" + token.text + "' is not supported yet");
    unexpected(token, expected);
}

void Parser::rejectStatement(const Token& token) {
    if (token.is(TokenKind::Keyword) && beginsStatement(token.keyword))
        throw SceneError(token.location, "'" + token.text + "' is not supported yet");
    if (token.is(TokenKind::Identifier))
        throw SceneError(token.location, "undeclared identifier '" + token.text + "'");
    unexpected(token, "an object, camera, light_source or directive");
}

void Parser::warn(SourceLocation where, std::string message) {
    warnings_.push_back({Severity::Warning, where, std::move(message)});
}

// ---------------------------------------------------------------------------------------------------
// Statements

void Parser::parseStatement() {
    const Token& token = peek();
    if (token.is(TokenKind::Directive)) return parseDirective();
    if (token.is(TokenKind::Keyword)) {
        switch (token.keyword) {
        case Keyword::Camera: return parseCamera();
        case Keyword::LightSource: return parseLightSource();
        case Keyword::Sphere:
        case Keyword::Plane: return parseObject();
        case Keyword::Background: return parseBackground();
        case Keyword::GlobalSettings: return parseGlobalSettings();
        default: break;
        }
    }
    rejectStatement(token);
}

void Parser::parseDirective() {
    const Token directive = take();
    switch (directive.keyword) {
    case Keyword::Version: {
        const double version = parseFloat();
        accept(TokenKind::Semicolon);
        scene_.languageVersion = version;
        versionGiven_ = true;
        return;
    }
    case Keyword::Include: {
        const Token name = expect(TokenKind::String, "(the file name) after #include");
        tokens_.include(name.text, name.location);
        return;
    }
    case Keyword::Declare:
    case Keyword::Local: {
        const Token name = take();
        if (!name.is(TokenKind::Identifier)) {
            if (name.is(TokenKind::Keyword))
                throw SceneError(name.location, "cannot redeclare reserved word '" + name.text + "'");
            unexpected(name, "an identifier after " + directive.text);
        }
        expect(TokenKind::Equal, "after the identifier");
        symbols_[name.text] = parseExpression();
        accept(TokenKind::Semicolon);
        return;
    }
    default:
        throw SceneError(directive.location, "'" + directive.text + "' is not supported yet");
    }
}

void Parser::parseCamera() {
    take();
    expect(TokenKind::LeftBrace, "after 'camera'");
    // POV-Ray 3.5 and later apply camera items in a fixed order, whatever order the scene writes them in:
    // right, direction, angle, up, sky, location, then look_at.
    Camera& camera = scene_.camera;
    std::optional<double> angle;
    std::optional<glm::dvec3> lookAt;
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) break;
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::Perspective: camera.projection = Projection::Perspective; break;
        case Keyword::Orthographic: camera.projection = Projection::Orthographic; break;
        case Keyword::Location: camera.location = parseVector(); break;
        case Keyword::LookAt: lookAt = parseVector(); break;
        case Keyword::Right: camera.right = parseVector(); break;
        case Keyword::Up: camera.up = parseVector(); break;
        case Keyword::Direction: camera.direction = parseVector(); break;
        case Keyword::Sky: camera.sky = parseVector(); break;
        case Keyword::Angle: {
            angle = parseFloat();
            if (*angle < 0) throw SceneError(token.location, "negative viewing angle");
            if (*angle >= 180) throw SceneError(token.location, "viewing angle has to be smaller than 180 degrees");
            break;
        }
        default:
            reject(token, "a camera item or '}'");
        }
    }
    if (angle && *angle > 0) {
        const double directionLength = glm::length(camera.right) / std::tan(*angle * M_PI / 360.0) / 2.0;
        camera.direction = glm::normalize(camera.direction) * directionLength;
    }
    if (lookAt) {
        const double directionLength = glm::length(camera.direction);
        const double upLength = glm::length(camera.up);
        const double rightLength = glm::length(camera.right);
        const double handedness = glm::dot(glm::cross(camera.up, camera.direction), camera.right);
        const glm::dvec3 toTarget = *lookAt - camera.location;
        if (glm::dot(toTarget, toTarget) < 1e-10)
            throw SceneError(peek().location, "camera location and look_at point must be different");
        camera.direction = glm::normalize(toTarget);
        glm::dvec3 right = glm::cross(camera.sky, camera.direction);
        if (glm::dot(right, right) < 1e-20) {
            warn(peek().location, "camera look_at direction and sky direction should differ; using the right vector");
            right = camera.right;
        }
        camera.right = glm::normalize(right);
        camera.up = glm::cross(camera.direction, camera.right);
        camera.direction *= directionLength;
        camera.right *= handedness > 0 ? rightLength : -rightLength;
        camera.up *= upLength;
    }
}

void Parser::parseLightSource() {
    take();
    expect(TokenKind::LeftBrace, "after 'light_source'");
    LightSource light;
    light.position = parseVector();
    acceptComma();
    light.color = parseColor();
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) break;
        reject(token, "a light_source item or '}'");
    }
    scene_.lights.push_back(light);
}

void Parser::parseObject() {
    SceneObject object;
    object.shape = peek().is(Keyword::Sphere) ? parseSphere() : parsePlane();
    parseObjectModifiers(object);
    scene_.objects.push_back(std::move(object));
}

Shape Parser::parseSphere() {
    take();
    expect(TokenKind::LeftBrace, "after 'sphere'");
    Sphere sphere;
    sphere.center = parseVector();
    acceptComma();
    sphere.radius = parseFloat();
    return sphere;
}

Shape Parser::parsePlane() {
    take();
    expect(TokenKind::LeftBrace, "after 'plane'");
    Plane plane;
    const Token normalToken = peek();
    plane.normal = parseVector();
    const double length = glm::length(plane.normal);
    if (length == 0) throw SceneError(normalToken.location, "degenerate plane normal");
    acceptComma();
    // The plane is dot(p, normal) = distance with the normal as written; dividing both by the normal's
    // length keeps that equation and leaves a unit normal.
    plane.distance = parseFloat() / length;
    plane.normal /= length;
    return plane;
}

void Parser::parseObjectModifiers(SceneObject& object) {
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) return;
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::Pigment: tokens_.unget(token); parsePigment(object.texture.pigment); break;
        case Keyword::Finish: tokens_.unget(token); parseFinish(object.texture.finish); break;
        case Keyword::Texture: tokens_.unget(token); parseTexture(object.texture); break;
        default:
            reject(token, "an object modifier or '}'");
        }
    }
}

void Parser::parseTexture(Texture& texture) {
    take();
    expect(TokenKind::LeftBrace, "after 'texture'");
    for (;;) {
        const Token& token = peek();
        if (token.is(Keyword::Pigment)) parsePigment(texture.pigment);
        else if (token.is(Keyword::Finish)) parseFinish(texture.finish);
        else if (accept(TokenKind::RightBrace)) return;
        else reject(token, "'pigment', 'finish' or '}'");
    }
}

void Parser::parsePigment(Pigment& pigment) {
    take();
    expect(TokenKind::LeftBrace, "after 'pigment'");
    if (accept(TokenKind::RightBrace)) return;
    pigment.color = parseColor();
    expect(TokenKind::RightBrace, "to close the pigment");
}

void Parser::parseFinish(Finish& finish) {
    take();
    expect(TokenKind::LeftBrace, "after 'finish'");
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) return;
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::Ambient: finish.ambient = parseColor().rgb.r; break;
        case Keyword::Diffuse: finish.diffuse = parseFloat(); break;
        default:
            reject(token, "a finish item or '}'");
        }
    }
}

void Parser::parseBackground() {
    take();
    expect(TokenKind::LeftBrace, "after 'background'");
    scene_.background = parseColor();
    expect(TokenKind::RightBrace, "to close the background");
}

void Parser::parseGlobalSettings() {
    take();
    expect(TokenKind::LeftBrace, "after 'global_settings'");
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) return;
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::AssumedGamma: scene_.globals.assumedGamma = parseFloat(); break;
        case Keyword::AmbientLight: scene_.globals.ambientLight = parseColor().rgb; break;
        default:
            reject(token, "a global setting or '}'");
        }
    }
}

}  // namespace povtrace
