#include "parser/parser.h"

#include "parser/array.h"
#include "parser/lookup.h"
#include "scene/texture_transform.h"

#include "geometry/csg_child_boxes.h"
#include "geometry/intersect.h"
#include "geometry/shape_hits.h"
#include "geometry/text.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <optional>

namespace povtrace {

ParseResult parseScene(SourceManager& sources, FileId file, const ParseOptions& options) {
    return Parser(sources, file, options).run();
}

Parser::Parser(SourceManager& sources, FileId file, const ParseOptions& options)
    : tokens_(sources, file, options.libraryPaths), options_(options) {
    for (const auto& [name, value] : options.declarations) {
        // As POV-Ray: the first Declare= of a name wins.
        if (symbols_.lookup(name)) continue;
        Symbol symbol;
        symbol.value = value;
        symbols_.declare(name, std::move(symbol));
    }
    // file_exists looks where #include looks.
    builtinContext_.fileExists = [this](const std::string& name) {
        const auto path = tokens_.resolve(name);
        std::error_code ignored;
        return !path.empty() && std::filesystem::is_regular_file(path, ignored);
    };
    // An included file's #local identifiers end with the file.
    tokens_.onFileEnd([this] { symbols_.closeScope(); });
}

ParseResult Parser::run() {
    while (!peek().is(TokenKind::EndOfFile)) parseStatement();
    if (!controls_.empty()) {
        static constexpr const char* names[] = {"#if", "#switch", "#while", "#for", "macro call"};
        throw SceneError(controls_.back().opened,
                         std::string("this ") + names[int(controls_.back().kind)] + " has no #end");
    }
    *shapeFunctionContext_ = functionContext();
    return {std::move(scene_), std::move(warnings_)};
}

// ---------------------------------------------------------------------------------------------------
// Token access

const Token& Parser::peek() {
    for (;;) {
        const Token& token = tokens_.peek();
        if (token.is(TokenKind::Directive)) {
            executeDirective();
            continue;
        }
        if (token.is(TokenKind::Identifier) && !knownNotMacro(token)) {
            const Symbol* symbol = symbols_.lookup(token.text);
            if (symbol && symbol->macro) {
                auto macro = symbol->macro;
                const Token name = takeRaw();
                invokeMacro(name, std::move(macro));
                continue;
            }
            notMacro_ = {token.location, symbols_.generation()};
        }
        return token;
    }
}

const Token& Parser::peekOperator() {
    for (;;) {
        const Token& token = tokens_.peek();
        if (!token.is(TokenKind::Directive) || controls_.empty()) return token;
        // What only closes a macro or a conditional has nothing to run before the expression ends:
        // POV-Ray's tokenizer passes it on the way to the operator (`#else` here ends a branch that
        // ran). Not at the top level of a #declare's numeric value (or a macro argument's, an array
        // element's), nor for the ';' after it: there POV-Ray passes only a macro's #end, and
        // `#declare V = M();` with M's value chosen by #if is an error. In parentheses it is fine.
        const Control::Kind open = controls_.back().kind;
        const bool strict = strictDepth_ > 0 && expressionDepth_ <= strictDepth_;
        const bool closes =
            (token.keyword == Keyword::End &&
             (open == Control::Kind::Macro || (!strict && (open == Control::Kind::If || open == Control::Kind::Switch)))) ||
            (!strict && (token.keyword == Keyword::Else || token.keyword == Keyword::Elseif) && open == Control::Kind::If);
        if (!closes) return token;
        executeDirective();
    }
}

Token Parser::take() {
    peek();
    return takeRaw();
}

bool Parser::accept(TokenKind kind) {
    if (!peek().is(kind)) return false;
    tokens_.skip();
    return true;
}

bool Parser::accept(Keyword keyword) {
    if (!peek().is(keyword)) return false;
    tokens_.skip();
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

// The keywords that begin an object: shapes, CSG and `object`.
bool isObjectKeyword(Keyword keyword) {
    switch (keyword) {
    case Keyword::BicubicPatch: case Keyword::Blob: case Keyword::Box: case Keyword::Cone: case Keyword::Cubic:
    case Keyword::Cylinder: case Keyword::Difference: case Keyword::Disc: case Keyword::HeightField:
    case Keyword::Intersection: case Keyword::Isosurface: case Keyword::JuliaFractal: case Keyword::Lathe:
    case Keyword::LightGroup: case Keyword::Merge: case Keyword::Mesh: case Keyword::Mesh2: case Keyword::Object:
    case Keyword::Ovus: case Keyword::Parametric: case Keyword::Plane: case Keyword::Poly: case Keyword::Polygon:
    case Keyword::Polynomial: case Keyword::Prism: case Keyword::Quadric: case Keyword::Quartic:
    case Keyword::SmoothTriangle: case Keyword::Sor: case Keyword::Sphere: case Keyword::SphereSweep:
    case Keyword::Superellipsoid: case Keyword::Text: case Keyword::Torus: case Keyword::Triangle:
    case Keyword::Union:
        return true;
    default: return false;
    }
}

// The keywords that begin a statement in POV-Ray's grammar: objects, lights, atmospheric effects.
bool beginsStatement(Keyword keyword) {
    switch (keyword) {
    case Keyword::LightSource: case Keyword::Media: case Keyword::Fog: case Keyword::Rainbow:
    case Keyword::SkySphere: case Keyword::Camera: case Keyword::Background: case Keyword::GlobalSettings:
        return true;
    default: return isObjectKeyword(keyword);
    }
}

}  // namespace

bool Parser::beginsColor(Keyword keyword) {
    switch (keyword) {
    case Keyword::Color: case Keyword::Colour: case Keyword::Rgb: case Keyword::Rgbf: case Keyword::Rgbt:
    case Keyword::Rgbft: case Keyword::Srgb: case Keyword::Srgbf: case Keyword::Srgbt: case Keyword::Srgbft:
    case Keyword::Red: case Keyword::Green: case Keyword::Blue: case Keyword::Filter: case Keyword::Transmit:
    case Keyword::Gray:
        return true;
    default: return false;
    }
}

void Parser::reject(const Token& token, const std::string& expected) {
    if (token.is(TokenKind::Keyword) && !beginsStatement(token.keyword))
        throw SceneError(token.location, "'" + token.text + "' is not supported yet");
    if (token.is(TokenKind::Identifier) && !symbols_.lookup(token.text)) undeclared(token);
    unexpected(token, expected);
}

void Parser::rejectStatement(const Token& token) {
    if (token.is(TokenKind::Keyword) && beginsStatement(token.keyword))
        throw SceneError(token.location, "'" + token.text + "' is not supported yet");
    if (token.is(TokenKind::Identifier) && !symbols_.lookup(token.text)) undeclared(token);
    unexpected(token, "an object, camera, light_source or directive");
}

void Parser::undeclared(const Token& token) {
    std::string message = "undeclared identifier '" + token.text + "'";
    if (const auto suggestion = closestName(token.text, symbols_.visibleNames()))
        message += "; did you mean '" + *suggestion + "'?";
    throw SceneError(token.location, message);
}

void Parser::warn(SourceLocation where, std::string message) {
    warnings_.push_back({Severity::Warning, where, std::move(message)});
}

// ---------------------------------------------------------------------------------------------------
// Statements

bool Parser::beginsObject(const Token& token) const {
    return token.is(TokenKind::Keyword) && isObjectKeyword(token.keyword);
}

bool Parser::beginsObjectOrName(const Token& token) const {
    if (beginsObject(token)) return true;
    if (!token.is(TokenKind::Identifier)) return false;
    const Symbol* symbol = symbols_.lookup(token.text);
    return declared<SceneObject>(symbol) != nullptr;
}

SceneObject Parser::parseObjectOrName() {
    if (beginsObject(peek())) return parseObject();
    const Token name = take();
    const SceneObject* object = declared<SceneObject>(symbols_.lookup(name.text));
    if (!object) unexpected(name, "an object");
    return *object;
}

void Parser::addToScene(SceneObject object) {
    releaseLights(object, Transform{});
    placeInScene(std::move(object));
}

// POV-Ray lights the scene with every light source in a CSG put in it, moved as the CSG is. A light
// group keeps its lights; until the renderer draws light groups, copies of them light everything.
void Parser::releaseLights(SceneObject& object, const Transform& outer) {
    auto* csg = std::get_if<Csg>(&object.shape);
    if (!csg) return;
    const Transform toWorld = object.transform.then(outer);
    for (SceneObject& child : csg->children) releaseLights(child, toWorld);
    for (LightSource light : csg->lights) {
        transformLight(light, toWorld);
        scene_.lights.push_back(std::move(light));
    }
    if (!csg->lightGroup) csg->lights.clear();
}

void Parser::placeInScene(SceneObject object) {
    // A union is drawn as its children, each moved by the union's transformation and, where it has
    // none of its own, wearing the union's texture. Other CSG stays whole: it needs the children's
    // insides; so does a union that is clipped, inverted or has an interior texture, which would look
    // different split up, and a light group, whose lights are its own; so does a bounded one, since a
    // ray that misses the bound misses all of it.
    // What gives no texture of its own wears #default's as it stands now, when the object is put in
    // the scene, not as it stood where the object was written or declared (POV-Ray's Post_Process).
    if (!object.hasTexture) object.texture = defaultTexture_;
    auto* csg = std::get_if<Csg>(&object.shape);
    const bool keepWhole = !object.clippedBy.empty() || !object.boundedBy.empty() || object.inverse ||
                           object.interiorTexture.has_value();
    if (!csg || csg->kind != CsgKind::Union || csg->lightGroup || keepWhole) {
        boxCsgChildren(object);  // its transformations are final now
        scene_.objects.push_back(std::move(object));
        return;
    }
    for (SceneObject& child : csg->children) {
        // The child's own appearance was given in the union's space; the union's, in the world's.
        // (uv-mapped children's textures follow their surfaces instead.)
        if (child.hasTexture && !child.uvMapping) transformTexture(child.texture.edit(), object.transform);
        if (child.interiorTexture && !child.uvMapping) transformTexture(*child.interiorTexture, object.transform);
        if (child.interior) transformInterior(*child.interior, object.transform);
        child.transform = child.transform.then(object.transform);
        if (!child.interior && object.interior) child.interior = object.interior;
        if (!child.hasTexture && object.hasTexture) {
            child.texture = object.texture;
            child.hasTexture = true;
        }
        child.noShadow = child.noShadow || object.noShadow;
        child.noImage = child.noImage || object.noImage;
        child.noReflection = child.noReflection || object.noReflection;
        child.doubleIlluminate = child.doubleIlluminate || object.doubleIlluminate;
        child.noRadiosity = child.noRadiosity || object.noRadiosity;
        if (object.photons.given && !child.photons.given) child.photons = object.photons;
        placeInScene(std::move(child));
    }
}

void Parser::parseStatement() {
    const Token& token = peek();
    if (beginsObjectOrName(token)) return addToScene(parseObjectOrName());
    if (token.is(TokenKind::Keyword)) {
        switch (token.keyword) {
        case Keyword::Camera: return parseCamera();
        case Keyword::LightSource: {
            LightSource light = parseLightSource();
            // The object a light looks like is drawn where the light is, casting no shadow.
            if (light.looksLike) addToScene(*light.looksLike);
            scene_.lights.push_back(std::move(light));
            return;
        }
        case Keyword::Background: return parseBackground();
        case Keyword::GlobalSettings: return parseGlobalSettings();
        case Keyword::Fog:
        case Keyword::Rainbow:
        case Keyword::SkySphere: return addAtmosphere(token);
        case Keyword::Media: {
            Media media;
            parseMedia(media);
            scene_.atmosphere.push_back(std::move(media));
            return;
        }
        case Keyword::Default: {
            // `default { }` without '#': the old spelling of #default, still accepted.
            const Token keyword = take();
            return directiveDefault(keyword);
        }
        default: break;
        }
    }
    rejectStatement(take());
}

Value Parser::parseRValue() {
    const Token& next = peek();
    if (beginsObject(next)) return Value(std::make_shared<const DeclaredThing>(DeclaredThing{parseObject()}));
    if (auto appearance = parseDeclaredAppearance()) return std::move(*appearance);
    if (next.is(TokenKind::Keyword)) {
        switch (next.keyword) {
        case Keyword::LightSource:
            return Value(std::make_shared<const DeclaredThing>(DeclaredThing{parseLightSource()}));
        case Keyword::Transform: {
            take();
            return Value(std::make_shared<const DeclaredThing>(DeclaredThing{parseTransformBlock()}));
        }
        case Keyword::Fog: return Value(std::make_shared<const DeclaredThing>(DeclaredThing{parseFog()}));
        case Keyword::Rainbow: return Value(std::make_shared<const DeclaredThing>(DeclaredThing{parseRainbow()}));
        case Keyword::SkySphere: return Value(std::make_shared<const DeclaredThing>(DeclaredThing{parseSkySphere()}));
        case Keyword::Function: return parseFunctionDeclaration();
        case Keyword::Spline: return Value(std::make_shared<const DeclaredThing>(DeclaredThing{parseSpline()}));
        case Keyword::Camera: {
            const Camera saved = scene_.camera;
            parseCamera();
            Camera camera = scene_.camera;
            scene_.camera = saved;
            return Value(std::make_shared<const DeclaredThing>(DeclaredThing{camera}));
        }
        default: break;
        }
        if (beginsStatement(next.keyword)) reject(take(), "a value");
    }
    const StrictOperators strict(*this, true);
    if (next.is(TokenKind::Keyword) && beginsColor(next.keyword)) return Value(parseColorBody());
    return parseExpression();
}


SceneObject Parser::parseObject(ShapeRule forcedRule) {
    SceneObject object;
    object.texture = defaultTexture_;
    const Token first = peek();  // a copy: acceptObjectCopy() reads on and puts tokens back
    switch (first.keyword) {
    case Keyword::Object: {
        take();
        expect(TokenKind::LeftBrace, "after 'object'");
        if (beginsObject(peek())) {
            // object { sphere { ... } modifiers }: the inner object, modified once more.
            object = parseObject();
            break;
        }
        const Token name = take();
        if (!name.is(TokenKind::Identifier)) unexpected(name, "the name of a declared object");
        const Value value = parseIdentifierValue(name, false);  // Objects[I] as well
        if (const LightSource* light = declared<LightSource>(value)) {
            // object { Light }: the light, moved by the object's transformations, as an empty CSG
            // holding it, which hands it to the scene when it is put there.
            Csg holder;
            holder.lights.push_back(*light);
            Transform transform;
            while (parseTransformItem(transform)) {}
            expect(TokenKind::RightBrace, "to close the object");
            transformLight(holder.lights.back(), transform);
            object.shape = std::move(holder);
            return object;
        }
        const SceneObject* base = declared<SceneObject>(value);
        if (!base) throw SceneError(name.location, "'" + name.text + "' is a " + value.kindName() + ", not an object");
        object = *base;
        break;
    }
    case Keyword::LightGroup: return parseLightGroup();
    case Keyword::Union: case Keyword::Merge: case Keyword::Intersection: case Keyword::Difference:
        if (auto copy = acceptObjectCopy()) {
            object = std::move(*copy);
            break;
        }
        object.shape = parseCsg();
        break;
    default: {
        if (auto copy = acceptObjectCopy()) {
            object = std::move(*copy);
            break;
        }
        const SourceLocation where = first.location;
        const ShapeRule rule = forcedRule ? forcedRule : shapeRule(first.keyword);
        if (!rule) reject(take(), "an object");
        object.shape = (this->*rule)();
        if (std::holds_alternative<Text>(object.shape)) object.transform = textTurn();
        if (!renderable(object.shape)) notRendered(where, shapeName(object.shape));
        break;
    }
    }
    parseObjectModifiers(object);
    return object;
}

// Any shape or CSG keyword followed by the name of a declared object, `mesh { Name MODIFIERS }`,
// copies that object whatever its kind (POV-Ray's Parse_Object_Id, at the start of every shape):
// the mesh_camera scenes hand their meshes on so. Otherwise the keyword and '{' are put back.
std::optional<SceneObject> Parser::acceptObjectCopy() {
    Token keyword = take();
    if (!peek().is(TokenKind::LeftBrace)) {
        tokens_.unget(std::move(keyword));
        return std::nullopt;
    }
    Token open = take();
    if (nextIsDeclaredObject()) {
        const Token name = take();
        const Value value = parseIdentifierValue(name, false);  // Objects[I] as well
        if (const SceneObject* base = declared<SceneObject>(value)) return *base;
        throw SceneError(name.location, "'" + name.text + "' is a " + value.kindName() + ", not an object");
    }
    tokens_.unget(std::move(open));
    tokens_.unget(std::move(keyword));
    return std::nullopt;
}

bool Parser::nextIsDeclaredObject() {
    const Token& next = peek();
    if (!next.is(TokenKind::Identifier)) return false;
    const Symbol* symbol = symbols_.lookup(next.text);
    if (declared<SceneObject>(symbol)) return true;
    // An array element is an object if the array holds objects: its elements are all of one kind.
    if (!symbol || !symbol->value || symbol->value->kind() != Value::Kind::Array) return false;
    for (const std::optional<Value>& element : symbol->value->array()->elements)
        if (element) return declared<SceneObject>(*element) != nullptr;
    return false;
}

// union { OBJECT... [MODIFIERS] } and its kin; light sources inside belong to the scene. A child may
// be the bare name of a declared object, as in POV-Ray.
Shape Parser::parseCsg() {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, ("after '" + keyword.text + "'").c_str());
    Csg csg;
    switch (keyword.keyword) {
    case Keyword::Merge: csg.kind = CsgKind::Merge; break;
    case Keyword::Intersection: csg.kind = CsgKind::Intersection; break;
    case Keyword::Difference: csg.kind = CsgKind::Difference; break;
    default: csg.kind = CsgKind::Union; break;
    }
    for (;;) {
        const Token& next = peek();
        if (beginsObjectOrName(next)) csg.children.push_back(parseObjectOrName());
        else if (next.is(Keyword::LightSource)) csg.lights.push_back(parseLightSource());
        else break;
    }
    return csg;
}

// light_group { OBJECT|LIGHT... [TRANSFORMATION|global_lights [B]|photons { }]... }: a union whose
// lights light its children only. It takes no other modifier, and no `light_group { Name }` copy: a
// name is a child.
SceneObject Parser::parseLightGroup() {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, "after 'light_group'");
    SceneObject object;
    object.texture = defaultTexture_;
    Csg group;
    group.lightGroup = true;
    for (;;) {
        const Token& next = peek();
        if (beginsObjectOrName(next)) group.children.push_back(parseObjectOrName());
        else if (next.is(Keyword::LightSource)) group.lights.push_back(parseLightSource());
        else break;
    }
    for (;;) {
        Transform step;
        if (parseTransformItem(step)) {
            // Kept as a transformation (the group's shape is set below): its lights move with it.
            moveObject(object, step, Keyword::None);
        } else if (accept(Keyword::GlobalLights)) {
            group.globalLights = (beginsFloat(peekOperator()) ? parseFloat() : 1.0) > 0.5;
        } else if (peek().is(Keyword::Photons)) {
            parseObjectPhotons(object.photons);
        } else {
            break;
        }
    }
    expect(TokenKind::RightBrace, "to close the light_group");
    object.shape = std::move(group);
    notRendered(keyword.location, "light_group");
    return object;
}

bool Parser::parseTransformItem(Transform& transform) {
    const Token& token = peek();
    if (!token.is(TokenKind::Keyword)) return false;
    switch (token.keyword) {
    case Keyword::Translate: take(); transform = transform.then(Transform::translation(parseVector())); return true;
    case Keyword::Rotate: take(); transform = transform.then(Transform::rotation(parseVector())); return true;
    case Keyword::Scale: {
        const Token scale = take();
        glm::dvec3 factors = parseVector();
        for (int i = 0; i < 3; ++i) {
            if (factors[i] == 0.0) {
                // POV-Ray turns a zero scale into 1, with a warning, rather than flatten the object.
                warn(scale.location, "scale by zero changed to 1");
                factors[i] = 1.0;
            }
        }
        transform = transform.then(Transform::scaling(factors));
        return true;
    }
    case Keyword::Matrix: {
        take();
        const Token open = expect(TokenKind::LeftAngle, "to start the matrix");
        std::array<double, 12> m{};
        ++insideVector_;
        for (int i = 0; i < 12; ++i) {
            m[i] = parseFloat();
            if (i < 11) expect(TokenKind::Comma, "between the matrix's 12 values");
        }
        --insideVector_;
        expect(TokenKind::RightAngle, "to close the matrix");
        (void)open;
        transform = transform.then(Transform::fromPovrayMatrix(m));
        return true;
    }
    case Keyword::Transform: {
        take();
        transform = transform.then(parseTransformBlock());
        return true;
    }
    default: return false;
    }
}

// transform { [TRANSFORM_IDENTIFIER] [inverse] [translate|rotate|scale|matrix|transform ...] }
// or `transform Identifier`.
Transform Parser::parseTransformBlock() {
    auto named = [&](const Token& name) {
        const Symbol* symbol = symbols_.lookup(name.text);
        if (!symbol || !symbol->value || symbol->value->kind() != Value::Kind::Thing ||
            !std::holds_alternative<Transform>(symbol->value->thing()->thing))
            throw SceneError(name.location, "'" + name.text + "' is not a transform");
        return std::get<Transform>(symbol->value->thing()->thing);
    };
    if (peek().is(TokenKind::Identifier)) return named(take());
    expect(TokenKind::LeftBrace, "after 'transform'");
    Transform result;
    bool invert = false;
    for (;;) {
        if (parseTransformItem(result)) continue;
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) break;
        if (token.is(Keyword::Inverse)) invert = true;
        else if (token.is(TokenKind::Identifier)) result = result.then(named(token));
        else reject(token, "a transformation or '}'");
    }
    return invert ? result.inverted() : result;
}

void Parser::parseObjectModifiers(SceneObject& object) {
    for (;;) {
        Transform step;
        const Keyword kind = peek().is(TokenKind::Keyword) ? peek().keyword : Keyword::None;
        if (parseTransformItem(step)) {
            moveObject(object, step, kind);
            continue;
        }
        if (parseAppearanceModifier(object)) continue;
        const Token& token = peek();
        if (token.is(TokenKind::RightBrace)) {
            take();
            return;
        }
        const Keyword item = token.kind == TokenKind::Keyword ? token.keyword : Keyword::None;
        switch (item) {
        case Keyword::NoShadow: take(); object.noShadow = true; break;
        case Keyword::NoImage: take(); object.noImage = true; break;
        case Keyword::NoReflection: take(); object.noReflection = true; break;
        case Keyword::DoubleIlluminate: take(); object.doubleIlluminate = true; break;
        case Keyword::NoRadiosity: take(); object.noRadiosity = parseOptionalSwitch(); break;
        case Keyword::Hollow: {
            take();
            object.hollow = beginsFloat(peekOperator()) ? parseCondition() : true;
            break;
        }
        default:
            // clipped_by, inverse, sturm, photons and the like (object_modifiers.cpp)
            if (!parseGeometryModifier(object)) reject(take(), "an object modifier or '}'");
        }
    }
}

bool Parser::beginsFloat(const Token& token) const {
    switch (token.kind) {
    case TokenKind::Number: case TokenKind::LeftParen: case TokenKind::Minus: case TokenKind::Plus:
    case TokenKind::Bang:
        return true;
    case TokenKind::Identifier: return true;
    case TokenKind::Keyword:
        return token.keyword == Keyword::True || token.keyword == Keyword::False || token.keyword == Keyword::On ||
               token.keyword == Keyword::Off || token.keyword == Keyword::Yes || token.keyword == Keyword::No ||
               findBuiltin(token.keyword) != nullptr;
    default: return false;
    }
}

void Parser::skipBlock(const Token& keyword) {
    // The block's contents are read, directives and all, but not modelled yet.
    expect(TokenKind::LeftBrace, ("after '" + keyword.text + "'").c_str());
    skipToBlockEnd(keyword);
    notRendered(keyword.location, keyword.text);
}

void Parser::skipToBlockEnd(const Token& opener) {
    for (int depth = 1; depth > 0;) {
        const Token token = take();
        if (token.is(TokenKind::EndOfFile)) throw SceneError(opener.location, "'" + opener.text + "' block never ends");
        if (token.is(TokenKind::LeftBrace)) ++depth;
        if (token.is(TokenKind::RightBrace)) --depth;
    }
}

void Parser::notRendered(SourceLocation where, const std::string& feature) {
    if (deferredReports_ > 0) return;
    if (!reportedFeatures_.insert(feature).second) return;
    warn(where, feature + " is not rendered yet");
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
    GlobalSettings& globals = scene_.globals;
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) return;
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::AssumedGamma: globals.assumedGamma = parseFloat(); break;
        case Keyword::AmbientLight: globals.ambientLight = parseColor().rgb; break;
        case Keyword::MaxTraceLevel: globals.maxTraceLevel = int(parseFloat()); break;
        case Keyword::AdcBailout: globals.adcBailout = parseFloat(); break;
        case Keyword::NoiseGenerator: globals.noiseGenerator = int(parseFloat()); break;
        case Keyword::NumberOfWaves:
            globals.numberOfWaves = int(parseFloat());
            if (globals.numberOfWaves <= 0) {
                warn(token.location, "number_of_waves must be greater than 0; changed to 1");
                globals.numberOfWaves = 1;
            }
            break;
        case Keyword::IridWavelength: globals.iridWavelength = parseColor().rgb; break;
        case Keyword::MaxIntersections:
        case Keyword::MmPerUnit:
            parseExpression();  // settings that do not change POV-Ray 3.7's picture, or not yet
            break;
        case Keyword::HfGray16: if (beginsFloat(peekOperator())) parseExpression(); break;
        case Keyword::Charset: utf8Charset_ = take().is(Keyword::Utf8); break;
        case Keyword::Radiosity: parseRadiositySettings(token); break;
        case Keyword::Photons: parsePhotonSettings(globals.photons.emplace()); break;
        case Keyword::Subsurface: skipBlock(token); break;
        default: reject(token, "a global setting or '}'");
        }
    }
}

}  // namespace povtrace
