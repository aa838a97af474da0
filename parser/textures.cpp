// The texture grammar: pigment, normal, finish, texture, interior, media, material and their maps, as
// POV-Ray 3.7 reads them. Patterns are shared by pigments, normals, textures and densities; each says
// which keywords it takes (a color_map only in a pigment or density, accuracy only in a normal...), and
// POV-Ray's checks give the same errors here.

#include "parser/parser.h"

#include "image/image_io.h"
#include "image/palette.h"
#include "image/png_indices.h"
#include "parser/array.h"
#include "scene/texture_transform.h"
#include "texture/normal_perturbation.h"
#include "texture/pattern_value.h"
#include "texture/pigment_color.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>

namespace povtrace {

namespace {

template <typename T>
const T* declaredThing(const Value& value) {
    if (value.kind() != Value::Kind::Thing || !value.thing()) return nullptr;
    return std::get_if<T>(&value.thing()->thing);
}

template <typename T>
Value makeThing(T thing) {
    return Value(std::make_shared<const DeclaredThing>(DeclaredThing{std::move(thing)}));
}

[[noreturn]] void onlyIn(const Token& token, const char* where) {
    throw SceneError(token.location, "keyword '" + token.text + "' can only be used in a " + where + " statement");
}

[[noreturn]] void notWith(const Token& token, const char* what) {
    throw SceneError(token.location, "keyword '" + token.text + "' cannot be used with " + what);
}

// The patterns that take nothing but their keyword.
struct SimplePattern {
    Keyword keyword;
    PatternKind kind;
};
constexpr SimplePattern kSimplePatterns[] = {
    {Keyword::Aoi, PatternKind::Aoi},           {Keyword::Average, PatternKind::Average},
    {Keyword::Boxed, PatternKind::Boxed},       {Keyword::Bozo, PatternKind::Bozo},
    {Keyword::Bumps, PatternKind::Bumps},       {Keyword::Cells, PatternKind::Cells},
    {Keyword::Cylindrical, PatternKind::Cylindrical}, {Keyword::Dents, PatternKind::Dents},
    {Keyword::Granite, PatternKind::Granite},   {Keyword::Leopard, PatternKind::Leopard},
    {Keyword::Onion, PatternKind::Onion},       {Keyword::Planar, PatternKind::Planar},
    {Keyword::Radial, PatternKind::Radial},     {Keyword::Ripples, PatternKind::Ripples},
    {Keyword::Spherical, PatternKind::Spherical}, {Keyword::Spotted, PatternKind::Spotted},
    {Keyword::Waves, PatternKind::Waves},       {Keyword::Wrinkles, PatternKind::Wrinkles},
};

// The tilings, whose list of colours (or pigments, normals, textures) follows the keyword.
struct ListPattern {
    Keyword keyword;
    PatternKind kind;
    int count;
};
constexpr ListPattern kListPatterns[] = {
    {Keyword::Checker, PatternKind::Checker, 2},       {Keyword::Hexagon, PatternKind::Hexagon, 3},
    {Keyword::Brick, PatternKind::Brick, 2},           {Keyword::Square, PatternKind::Square, 4},
    {Keyword::Triangular, PatternKind::Triangular, 6}, {Keyword::Cubic, PatternKind::Cubic, 6},
};

// Patterns whose values are indices into a list: no colour, pigment, normal or texture map goes with
// them, and neither with a plain colour, an object pattern or an image.
bool takesNoMap(PatternKind kind) {
    switch (kind) {
    case PatternKind::Checker: case PatternKind::Brick: case PatternKind::Hexagon: case PatternKind::Square:
    case PatternKind::Triangular: case PatternKind::Cubic: case PatternKind::Plain: case PatternKind::Object:
    case PatternKind::ImageMap: case PatternKind::BumpMap:
        return true;
    default: return false;
    }
}

bool isFractal(PatternKind kind) {
    return kind == PatternKind::Mandel || kind == PatternKind::Julia || kind == PatternKind::Magnet;
}

// The image file types, by keyword and by file extension.
struct ImageType {
    Keyword keyword;
    const char* name;
};
constexpr ImageType kImageTypes[] = {
    {Keyword::Gif, "gif"}, {Keyword::Iff, "iff"}, {Keyword::Pot, "pot"}, {Keyword::Sys, "sys"},
    {Keyword::Tga, "tga"}, {Keyword::Png, "png"}, {Keyword::Pgm, "pgm"}, {Keyword::Ppm, "ppm"},
    {Keyword::Jpeg, "jpeg"}, {Keyword::Tiff, "tiff"}, {Keyword::Bmp, "bmp"}, {Keyword::Exr, "exr"},
    {Keyword::Hdr, "hdr"},
};
struct ImageExtension {
    const char* extension;
    const char* type;
};
constexpr ImageExtension kImageExtensions[] = {
    {"tga", "tga"}, {"png", "png"}, {"jpg", "jpeg"}, {"jpeg", "jpeg"}, {"ppm", "ppm"}, {"pgm", "pgm"},
    {"gif", "gif"}, {"iff", "iff"}, {"tif", "tiff"}, {"tiff", "tiff"}, {"bmp", "bmp"}, {"exr", "exr"},
    {"hdr", "hdr"},
};

// A df3 file: three big-endian 16-bit sizes, then the values, x fastest, each of 1, 2 or 4 big-endian
// bytes as the file's length implies. Null when the length fits none.
std::shared_ptr<const DensityGrid> readDensityGrid(std::istream& in) {
    const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (bytes.size() < 6) return nullptr;
    auto grid = std::make_shared<DensityGrid>();
    grid->sizeX = bytes[0] << 8 | bytes[1];
    grid->sizeY = bytes[2] << 8 | bytes[3];
    grid->sizeZ = bytes[4] << 8 | bytes[5];
    const std::size_t count = std::size_t(grid->sizeX) * std::size_t(grid->sizeY) * std::size_t(grid->sizeZ);
    const std::size_t length = bytes.size() - 6;
    std::size_t width = 0;
    for (std::size_t w : {4, 2, 1}) {
        if (count * w != length) continue;
        width = w;
        break;
    }
    if (width == 0) return nullptr;
    grid->maximum = width == 4 ? 4294967295.0 : width == 2 ? 65535.0 : 255.0;
    grid->values.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        std::uint32_t v = 0;
        for (std::size_t b = 0; b < width; ++b) v = v << 8 | bytes[6 + i * width + b];
        grid->values[i] = v;
    }
    return grid;
}

}  // namespace

// Puts `layer` (and the layers above it) over the layers of `base`. Only plain textures layer.
void Parser::addLayer(Texture& base, Texture layer, SourceLocation where) {
    if (!base.top().isPlain()) throw SceneError(where, "cannot layer over a patterned texture");
    if (!layer.isPlain()) throw SceneError(where, "cannot layer a patterned texture over another");
    std::vector<Texture> above = std::move(layer.layersAbove);
    layer.layersAbove.clear();
    base.layersAbove.push_back(std::move(layer));
    for (Texture& t : above) base.layersAbove.push_back(std::move(t));
}


// ---------------------------------------------------------------------------------------------------
// Helpers

bool Parser::nextIsFloat() {
    const Token& token = peek();
    if (token.is(TokenKind::Identifier)) {
        const Symbol* symbol = symbols_.lookup(token.text);
        return symbol && symbol->value && symbol->value->isFloat();
    }
    return beginsFloat(token);
}

bool Parser::nextIsExpression() {
    const Token& token = peek();
    switch (token.kind) {
    case TokenKind::Number: case TokenKind::LeftParen: case TokenKind::LeftAngle: case TokenKind::Minus:
    case TokenKind::Plus: case TokenKind::Bang:
        return true;
    case TokenKind::Identifier: {
        const Symbol* symbol = symbols_.lookup(token.text);
        return symbol && symbol->value && (symbol->value->isNumeric() || symbol->value->kind() == Value::Kind::Array);
    }
    case TokenKind::Keyword: return beginsColor(token.keyword) || beginsFloat(token);
    default: return false;
    }
}

template <typename T>
std::optional<T> Parser::acceptDeclared(const char* what) {
    const Token& next = peek();
    if (!next.is(TokenKind::Identifier)) return std::nullopt;
    const Symbol* symbol = symbols_.lookup(next.text);
    if (!symbol || !symbol->value) return std::nullopt;
    const bool isArray = symbol->value->kind() == Value::Kind::Array;
    if (!isArray && !declaredThing<T>(*symbol->value)) return std::nullopt;
    const Token name = take();
    const Value value = parseIdentifierValue(name, false);  // Things[I] as well
    if (const T* thing = declaredThing<T>(value)) return *thing;
    throw SceneError(name.location, "'" + name.text + "' is a " + value.kindName() + ", not a " + what);
}

// ---------------------------------------------------------------------------------------------------
// Patterns

// PATTERN_TYPE: the keyword that starts a pattern and what it takes. Returns how many list entries
// may follow (checker 2, hexagon 3...), 0 for other patterns, -1 if the next token starts no pattern.
int Parser::parsePatternKind(Pattern& pattern, PatternContext context, Normal* normal) {
    const Token& next = peek();
    if (!next.is(TokenKind::Keyword)) return -1;
    const Keyword keyword = next.keyword;
    for (const SimplePattern& simple : kSimplePatterns) {
        if (simple.keyword != keyword) continue;
        take();
        pattern.kind = simple.kind;
        return 0;
    }
    for (const ListPattern& list : kListPatterns) {
        if (list.keyword != keyword) continue;
        take();
        if (list.kind == PatternKind::Brick && pattern.kind != PatternKind::Brick)
            pattern.parameters.edit().brick = BrickParameters{};
        pattern.kind = list.kind;
        pattern.frequency = 0.0;
        return list.count;
    }
    const Token token = take();
    switch (keyword) {
    case Keyword::Agate:
        pattern.kind = PatternKind::Agate;
        pattern.parameters.edit().agateTurbulence = 1.0;
        if (!pattern.warps->turbulence) pattern.warps.edit().turbulence = Turbulence{};
        return 0;
    case Keyword::Marble: case Keyword::Wood:
        pattern.kind = keyword == Keyword::Marble ? PatternKind::Marble : PatternKind::Wood;
        pattern.wave = WaveType::Triangle;
        return 0;
    case Keyword::Spiral1: case Keyword::Spiral2:
        pattern.kind = keyword == Keyword::Spiral1 ? PatternKind::Spiral1 : PatternKind::Spiral2;
        pattern.parameters.edit().arms = int(parseFloat());
        pattern.wave = WaveType::Triangle;
        return 0;
    case Keyword::Gradient: {
        pattern.kind = PatternKind::Gradient;
        const glm::dvec3 v = parseVector();
        pattern.parameters.edit().gradient = glm::length(v) > 0 ? glm::normalize(v) : v;
        return 0;
    }
    case Keyword::Mandel:
        pattern.kind = PatternKind::Mandel;
        pattern.parameters.edit().fractal = FractalParameters{.iterations = int(parseFloat())};
        return 0;
    case Keyword::Julia: {
        pattern.kind = PatternKind::Julia;
        FractalParameters& fractal = pattern.parameters.edit().fractal;
        fractal = FractalParameters{};
        fractal.juliaCoordinate = glm::dvec2(parseVector());
        acceptComma();
        fractal.iterations = int(parseFloat());
        return 0;
    }
    case Keyword::Magnet: {
        pattern.kind = PatternKind::Magnet;
        FractalParameters& fractal = pattern.parameters.edit().fractal;
        fractal = FractalParameters{};
        fractal.exponent = 0;
        const Token typeToken = peek();
        fractal.magnetType = int(parseFloat());
        const Token form = take();
        if (form.is(Keyword::Mandel)) {
            if (fractal.magnetType != 1 && fractal.magnetType != 2)
                throw SceneError(typeToken.location, "invalid magnet-mandel pattern type; valid types are 1 and 2");
        } else if (form.is(Keyword::Julia)) {
            if (fractal.magnetType != 1 && fractal.magnetType != 2)
                throw SceneError(typeToken.location, "invalid magnet-julia pattern type; valid types are 1 and 2");
            fractal.magnetJulia = true;
            fractal.juliaCoordinate = glm::dvec2(parseVector());
            acceptComma();
        } else {
            throw SceneError(form.location, "invalid magnet pattern; valid types are 'mandel' and 'julia'");
        }
        fractal.iterations = int(parseFloat());
        return 0;
    }
    case Keyword::Crackle:
        pattern.kind = PatternKind::Crackle;
        pattern.parameters.edit().crackle = CrackleParameters{};
        return 0;
    case Keyword::Quilted: {
        pattern.kind = PatternKind::Quilted;
        PatternParameters& parameters = pattern.parameters.edit();
        parameters.control0 = parameters.control1 = 1.0;
        pattern.frequency = 0.0;
        return 0;
    }
    case Keyword::Facets:
        if (context != PatternContext::Normal) onlyIn(token, "normal");
        pattern.kind = PatternKind::Facets;
        pattern.parameters.edit().facets = FacetsParameters{};
        return 0;
    case Keyword::Tiling: {
        pattern.kind = PatternKind::Tiling;
        pattern.parameters.edit().tilingNumber = int(parseFloat());
        return 0;
    }
    case Keyword::Pavement:
        pattern.kind = PatternKind::Pavement;
        pattern.parameters.edit().pavement = PavementParameters{};
        return 0;
    case Keyword::Slope: parseSlopePattern(pattern); return 0;
    case Keyword::Function:
        pattern.kind = PatternKind::Function;
        tokens_.unget(Token(token));
        pattern.parameters.edit().function = parseFloatFunction();
        return 0;
    case Keyword::PigmentPattern: {
        expect(TokenKind::LeftBrace, "after 'pigment_pattern'");
        Pigment inner;
        parsePigmentBody(inner, PatternContext::Pigment);
        expect(TokenKind::RightBrace, "to close the pigment_pattern");
        pattern.kind = PatternKind::PigmentPattern;
        pattern.parameters.edit().pigment = std::make_shared<const Pigment>(std::move(inner));
        return 0;
    }
    case Keyword::Object: {
        // object { OBJECT LIST }: the list (of 2) is read by the caller, inside these braces.
        expect(TokenKind::LeftBrace, "after 'object'");
        SceneObject object;
        if (auto named = acceptDeclared<SceneObject>("object")) {
            object = std::move(*named);
            Transform step;
            while (parseTransformItem(step)) {}
            object.transform = object.transform.then(step);
        } else if (beginsObject(peek())) {
            object = parseObject();
        } else {
            unexpected(peek(), "an object or object identifier");
        }
        pattern.kind = PatternKind::Object;
        pattern.parameters.edit().object = std::make_shared<const SceneObject>(std::move(object));
        pattern.frequency = 0.0;
        return 2;
    }
    case Keyword::ImageMap:
        if (context != PatternContext::Pigment) onlyIn(token, "pigment");
        pattern.kind = PatternKind::ImageMap;
        pattern.frequency = 0.0;
        parseImageMapBlock(pattern.parameters.edit().image, token, nullptr);
        return 0;
    case Keyword::BumpMap: {
        if (context != PatternContext::Normal) onlyIn(token, "normal");
        pattern.kind = PatternKind::BumpMap;
        pattern.frequency = 0.0;
        ImageMap& image = pattern.parameters.edit().image;
        image = ImageMap{};
        // bump_size inside the block sets the normal's amount.
        parseImageMapBlock(image, token, normal ? &normal->amount : nullptr);
        attachPaletteIndices(image);
        return 0;
    }
    case Keyword::ImagePattern:
        pattern.kind = PatternKind::ImagePattern;
        pattern.frequency = 0.0;
        parseImageMapBlock(pattern.parameters.edit().image, token, nullptr);
        return 0;
    case Keyword::DensityFile: {
        pattern.kind = PatternKind::DensityFile;
        const Token df3 = take();
        if (!df3.is(Keyword::Df3)) unexpected(df3, "'df3' after 'density_file'");
        const Token name = peek();
        PatternParameters& parameters = pattern.parameters.edit();
        parameters.densityFile = parseString();
        // Read now, as POV-Ray does.
        const std::filesystem::path path = tokens_.resolve(parameters.densityFile);
        std::ifstream file(path, std::ios::binary);
        if (path.empty() || !file) throw SceneError(name.location, "cannot read media density file");
        parameters.densityGrid = readDensityGrid(file);
        if (!parameters.densityGrid) throw SceneError(name.location, "invalid density file size");
        return 0;
    }
    case Keyword::UvMapping:
        pattern.kind = PatternKind::UvMapping;
        return 1;  // one item, read by the caller as a body of its own kind
    default:
        if (beginsColor(keyword)) {
            if (context != PatternContext::Pigment && context != PatternContext::Density)
                onlyIn(token, "pigment or density");
            tokens_.unget(Token(token));
            return -2;  // a plain colour: the caller reads it
        }
        tokens_.unget(Token(token));
        return -1;
    }
}

// slope V | slope { [point_at] V [, LOW, HIGH] [altitude V [, LOW, HIGH]] }
void Parser::parseSlopePattern(Pattern& pattern) {
    pattern.kind = PatternKind::Slope;
    SlopeParameters& slope = pattern.parameters.edit().slope;
    slope = SlopeParameters{};
    if (!accept(TokenKind::LeftBrace)) {
        slope.slope = parseVector();
        return;
    }
    slope.pointAt = accept(Keyword::PointAt);
    slope.slope = parseVector();
    acceptComma();
    if (nextIsFloat()) slope.slopeRange[0] = parseFloat();
    acceptComma();
    if (nextIsFloat()) slope.slopeRange[1] = parseFloat();
    if (peek().is(Keyword::Altitude)) {
        const Token altitude = take();
        if (slope.pointAt) throw SceneError(altitude.location, "keyword 'altitude' cannot be used with 'point_at' in slope pattern");
        slope.altitude = parseVector();
        acceptComma();
        if (nextIsFloat()) slope.altitudeRange[0] = parseFloat();
        acceptComma();
        if (nextIsFloat()) slope.altitudeRange[1] = parseFloat();
    }
    expect(TokenKind::RightBrace, "to close the slope");
    if (!slope.pointAt && glm::length(slope.slope) == 0 && glm::length(slope.altitude) == 0)
        throw SceneError(peek().location, "zero length for both slope and gradient");
}

// PATTERN_MODIFIER, other than maps and transformations (which the pattern's owner reads). False if the
// next token is none.
bool Parser::parsePatternModifier(Pattern& pattern, Normal* normal) {
    const Token& next = peek();
    if (!next.is(TokenKind::Keyword)) return false;
    auto turbulence = [&]() -> Turbulence& {
        if (!pattern.warps->turbulence) pattern.warps.edit().turbulence = Turbulence{};
        return *pattern.warps.edit().turbulence;
    };
    // Only the modifiers of particular kinds change the pattern's parameters (and so unshare them).
    auto parameters = [&]() -> PatternParameters& { return pattern.parameters.edit(); };
    const PatternKind kind = pattern.kind;
    switch (next.keyword) {
    case Keyword::Accuracy: case Keyword::BumpSize: case Keyword::Solid: case Keyword::Exterior:
    case Keyword::Interior: case Keyword::Exponent: case Keyword::Coords: case Keyword::Size:
    case Keyword::Metric: case Keyword::Form: case Keyword::Offset: case Keyword::Turbulence:
    case Keyword::Octaves: case Keyword::Omega: case Keyword::Lambda: case Keyword::Frequency:
    case Keyword::RampWave: case Keyword::TriangleWave: case Keyword::SineWave: case Keyword::ScallopWave:
    case Keyword::CubicWave: case Keyword::PolyWave: case Keyword::Phase: case Keyword::NoiseGenerator:
    case Keyword::AgateTurb: case Keyword::BrickSize: case Keyword::Mortar: case Keyword::Interpolate:
    case Keyword::NumberOfSides: case Keyword::NumberOfTiles: case Keyword::Pattern: case Keyword::Warp:
    case Keyword::Control0: case Keyword::Control1: case Keyword::NoBumpScale:
        break;
    default: return false;
    }
    const Token token = take();
    switch (token.keyword) {
    case Keyword::Accuracy:
        if (!normal) throw SceneError(token.location, "accuracy can only be used with normal patterns");
        normal->accuracy = parseFloat();
        break;
    case Keyword::BumpSize:
        if (!normal) onlyIn(token, "normal");
        normal->amount = parseFloat();
        break;
    case Keyword::Solid:
        if (kind != PatternKind::Crackle) onlyIn(token, "crackle");
        parameters().crackle.solid = true;
        break;
    case Keyword::Exterior: case Keyword::Interior: {
        if (!isFractal(kind) && kind != PatternKind::Pavement) onlyIn(token, "mandel, julia, magnet or pavement");
        const bool exterior = token.is(Keyword::Exterior);
        if (kind == PatternKind::Pavement) {
            PavementParameters& pavement = parameters().pavement;
            (exterior ? pavement.exterior : pavement.interior) = int(parseFloat());
            break;
        }
        const Token value = peek();
        const int type = int(parseFloat());
        if (type < 0 || type > (exterior ? 8 : 6))
            throw SceneError(value.location, exterior ? "invalid fractal pattern exterior type; valid types are 0 to 8"
                                                      : "invalid fractal pattern interior type; valid types are 0 to 6");
        acceptComma();
        const double factor = parseFloat();
        FractalParameters& fractal = parameters().fractal;
        if (exterior) fractal.exteriorType = type, fractal.exteriorFactor = factor;
        else fractal.interiorType = type, fractal.interiorFactor = factor;
        break;
    }
    case Keyword::Exponent: {
        if (kind != PatternKind::Mandel && kind != PatternKind::Julia) onlyIn(token, "mandel or julia");
        const int exponent = int(parseFloat());
        if (exponent >= 2 && exponent <= 33) {
            parameters().fractal.exponent = exponent;
        } else {
            parameters().fractal.exponent = 2;
            warn(token.location, "invalid fractal pattern exponent; supported exponents are 2 to 33, using 2");
        }
        break;
    }
    case Keyword::Coords:
        if (kind != PatternKind::Facets) onlyIn(token, "facets");
        parameters().facets.coords = parseFloat();
        break;
    case Keyword::Size:
        if (kind != PatternKind::Facets) onlyIn(token, "facets");
        parameters().facets.size = parseFloat();
        break;
    case Keyword::Metric: {
        // A vector, of which only x counts, for older scenes' sake.
        if (kind != PatternKind::Facets && kind != PatternKind::Crackle) onlyIn(token, "facets or crackle");
        const double metric = parseVector().x;
        (kind == PatternKind::Facets ? parameters().facets.metric : parameters().crackle.metric) = metric;
        break;
    }
    case Keyword::Form:
        if (kind == PatternKind::Crackle) parameters().crackle.form = parseVector();
        else if (kind == PatternKind::Pavement) parameters().pavement.form = int(parseFloat());
        else onlyIn(token, "crackle or pavement");
        break;
    case Keyword::Offset:
        if (kind != PatternKind::Crackle) onlyIn(token, "crackle");
        parameters().crackle.offset = parseFloat();
        break;
    case Keyword::Turbulence: turbulence().amount = parseVector(); break;
    case Keyword::Octaves: turbulence().octaves = std::clamp(int(parseFloat()), 1, 10); break;
    case Keyword::Omega: turbulence().omega = parseFloat(); break;
    case Keyword::Lambda: turbulence().lambda = parseFloat(); break;
    case Keyword::Frequency: pattern.frequency = parseFloat(); break;
    case Keyword::RampWave: pattern.wave = WaveType::Ramp; break;
    case Keyword::TriangleWave: pattern.wave = WaveType::Triangle; break;
    case Keyword::SineWave: pattern.wave = WaveType::Sine; break;
    case Keyword::ScallopWave: pattern.wave = WaveType::Scallop; break;
    case Keyword::CubicWave: pattern.wave = WaveType::Cubic; break;
    case Keyword::PolyWave:
        pattern.wave = WaveType::Poly;
        if (nextIsFloat()) pattern.waveExponent = parseFloat();
        break;
    case Keyword::Phase: pattern.phase = parseFloat(); break;
    case Keyword::NoiseGenerator: {
        const int generator = int(parseFloat());
        if (generator < 0 || generator > 3)
            throw SceneError(token.location, "value for noise_generator must be 0, 1, 2, or 3");
        pattern.noiseGenerator = generator;
        break;
    }
    case Keyword::AgateTurb:
        if (kind != PatternKind::Agate) notWith(token, "non-agate");
        parameters().agateTurbulence = parseFloat();
        turbulence();
        break;
    case Keyword::BrickSize:
        if (kind != PatternKind::Brick) notWith(token, "non-brick");
        parameters().brick.size = parseVector();
        break;
    case Keyword::Mortar:
        if (kind != PatternKind::Brick) notWith(token, "non-brick");
        parameters().brick.mortar = parseFloat();
        break;
    case Keyword::Interpolate:
        if (kind != PatternKind::DensityFile) notWith(token, "non-density_file");
        parameters().densityInterpolation = int(parseFloat());
        break;
    case Keyword::NumberOfSides:
        if (kind != PatternKind::Pavement) onlyIn(token, "pavement");
        parameters().pavement.sides = int(parseFloat());
        break;
    case Keyword::NumberOfTiles:
        if (kind != PatternKind::Pavement) onlyIn(token, "pavement");
        parameters().pavement.tiles = int(parseFloat());
        break;
    case Keyword::Pattern:
        if (kind != PatternKind::Pavement) onlyIn(token, "pavement");
        parameters().pavement.pattern = int(parseFloat());
        break;
    case Keyword::Control0: case Keyword::Control1:
        if (kind != PatternKind::Quilted) notWith(token, "this pattern");
        (token.is(Keyword::Control0) ? parameters().control0 : parameters().control1) = parseFloat();
        break;
    case Keyword::Warp: parseWarp(pattern.warps.edit()); break;
    case Keyword::NoBumpScale: pattern.noBumpScale = true; break;
    default: break;
    }
    return true;
}

// The checks POV-Ray makes once a pattern's modifiers are read.
void Parser::checkPattern(const Pattern& pattern, SourceLocation where, bool hasMap) {
    if (pattern.kind == PatternKind::Average && !hasMap) throw SceneError(where, "average must have map");
    const int tilingNumber = pattern.parameters->tilingNumber;
    if (pattern.kind == PatternKind::Tiling && (tilingNumber < 1 || tilingNumber > 27))
        throw SceneError(where, "tiling number must be between 1 and 27");
    if (pattern.kind == PatternKind::Pavement) {
        const PavementParameters& p = pattern.parameters->pavement;
        static constexpr int most3[] = {1, 1, 1, 3, 4, 12}, most4[] = {1, 1, 2, 5, 12, 35}, most6[] = {1, 1, 3, 7, 22};
        const int* most = p.sides == 3 ? most3 : p.sides == 4 ? most4 : p.sides == 6 ? most6 : nullptr;
        const int tiles = p.sides == 6 ? 5 : 6;
        if (!most) throw SceneError(where, "number_of_sides of pavement must be 3, 4 or 6");
        if (p.tiles < 1 || p.tiles > tiles)
            throw SceneError(where, "number_of_tiles of pavement must be between 1 and " + std::to_string(tiles));
        if (p.pattern < 1 || p.pattern > most[p.tiles - 1])
            throw SceneError(where, "pattern value for pavement is out of range");
    }
}

// warp { turbulence V [octaves N] [omega F] [lambda F] | repeat V [offset V] [flip V] | black_hole C, R ...
//        | cylindrical ... | spherical ... | toroidal ... | planar [V, F] | cubic }
void Parser::parseWarp(WarpChain& chain) {
    expect(TokenKind::LeftBrace, "after 'warp'");
    const Token kind = take();
    switch (kind.kind == TokenKind::Keyword ? kind.keyword : Keyword::None) {
    case Keyword::Turbulence: {
        TurbulenceWarp warp;
        warp.turbulence.amount = parseVector();
        for (;;) {
            if (accept(Keyword::Octaves)) warp.turbulence.octaves = std::clamp(int(parseFloat()), 1, 10);
            else if (accept(Keyword::Omega)) warp.turbulence.omega = parseFloat();
            else if (accept(Keyword::Lambda)) warp.turbulence.lambda = parseFloat();
            else break;
        }
        chain.warps.push_back(warp);
        break;
    }
    case Keyword::Repeat: {
        RepeatWarp warp;
        const glm::dvec3 v = parseVector();
        int axes = 0;
        for (int i = 0; i < 3; ++i) {
            if (v[i] == 0.0) continue;
            if (axes++ > 0) throw SceneError(kind.location, "can only repeat along 1 axis");
            warp.axis = i;
        }
        if (axes == 0) throw SceneError(kind.location, "no axis specified in repeat");
        warp.width = v[warp.axis];
        for (;;) {
            if (accept(Keyword::Offset)) {
                warp.offset = parseVector();
            } else if (accept(Keyword::Flip)) {
                const glm::dvec3 flip = parseVector();
                for (int i = 0; i < 3; ++i) warp.flip[i] = flip[i] != 0.0 ? -1.0 : 1.0;
            } else {
                break;
            }
        }
        chain.warps.push_back(warp);
        break;
    }
    case Keyword::BlackHole: {
        BlackHoleWarp warp;
        warp.center = parseVector();
        acceptComma();
        warp.radius = parseFloat();
        for (;;) {
            if (accept(Keyword::Strength)) warp.strength = parseFloat();
            else if (accept(Keyword::Falloff)) warp.falloff = parseFloat();
            else if (accept(Keyword::Inverse)) warp.inverse = true;
            else if (accept(Keyword::Type)) warp.type = int(parseFloat());
            else if (accept(Keyword::Repeat)) warp.repeat = parseVector();
            else if (accept(Keyword::Turbulence)) warp.uncertainty = parseVector();
            else break;
        }
        chain.warps.push_back(warp);
        break;
    }
    case Keyword::Cylindrical: case Keyword::Spherical: case Keyword::Toroidal: {
        MappingWarp warp;
        warp.kind = kind.is(Keyword::Cylindrical) ? MappingWarp::Kind::Cylindrical
                  : kind.is(Keyword::Spherical)   ? MappingWarp::Kind::Spherical
                                                  : MappingWarp::Kind::Toroidal;
        for (;;) {
            if (accept(Keyword::Orientation)) {
                const glm::dvec3 v = parseVector();
                warp.orientation = glm::length(v) > 0 ? glm::normalize(v) : v;
            } else if (accept(Keyword::DistExp)) {
                warp.distanceExponent = parseFloat();
            } else if (warp.kind == MappingWarp::Kind::Toroidal && accept(Keyword::MajorRadius)) {
                warp.majorRadius = parseFloat();
            } else {
                break;
            }
        }
        chain.warps.push_back(warp);
        break;
    }
    case Keyword::Planar: {
        PlanarWarp warp;
        if (!peek().is(TokenKind::RightBrace)) {
            const glm::dvec3 v = parseVector();
            warp.orientation = glm::length(v) > 0 ? glm::normalize(v) : v;
            acceptComma();
            warp.offset = parseFloat();
        }
        chain.warps.push_back(warp);
        break;
    }
    case Keyword::Cubic: chain.warps.push_back(CubicWarp{}); break;
    default: unexpected(kind, "a warp type");
    }
    expect(TokenKind::RightBrace, "to close the warp");
}

// ---------------------------------------------------------------------------------------------------
// Images

// FILE_TYPE "name" [gamma G|srgb] [premultiplied B] | "name.ext" ... | function W, H { BODY }
void Parser::parseImageFile(ImageMap& image) {
    const Token& next = peek();
    if (next.is(Keyword::Function)) {
        const Token keyword = take();
        image.fromFunction = true;
        image.functionWidth = int(parseFloat() + 0.5);
        acceptComma();
        image.functionHeight = int(parseFloat() + 0.5);
        skipBlock(keyword);
        return;
    }
    bool typed = false;
    for (const ImageType& type : kImageTypes) {
        if (!next.is(type.keyword)) continue;
        take();
        image.fileType = type.name;
        typed = true;
        break;
    }
    const Token nameToken = peek();
    if (!typed && !nameToken.is(TokenKind::String) && !nameToken.is(TokenKind::Identifier) &&
        !(nameToken.is(TokenKind::Keyword) && findBuiltin(nameToken.keyword)))
        unexpected(nameToken, "an image file type or file name");
    image.fileName = parseString();
    if (!typed) {
        const auto dot = image.fileName.find_last_of('.');
        const auto slash = image.fileName.find_last_of("/\\");
        if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
            image.fileType = "png";  // the output file type, as POV-Ray infers it
        } else {
            std::string extension = image.fileName.substr(dot + 1);
            for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
            for (const ImageExtension& known : kImageExtensions)
                if (extension == known.extension) image.fileType = known.type;
            if (image.fileType.empty())
                throw SceneError(nameToken.location, "could not determine valid image file type from extension");
        }
    }
    // Read now, as POV-Ray does; a file that cannot be read leaves the image without a picture.
    const std::filesystem::path path = tokens_.resolve(image.fileName);
    std::error_code ignored;
    if (!path.empty() && std::filesystem::is_regular_file(path, ignored)) {
        try {
            image.picture = std::make_shared<const Image>(readImage(path));
        } catch (const std::exception&) {
            image.picture.reset();
        }
    }
    for (;;) {
        if (accept(Keyword::Gamma)) {
            if (accept(Keyword::Srgb)) {
                image.srgb = true;
                image.gamma.reset();
                continue;
            }
            const Token value = peek();
            const double gamma = parseFloat();
            if (gamma <= 0) throw SceneError(value.location, "gamma value must be positive");
            image.gamma = gamma;
            image.srgb = false;
        } else if (accept(Keyword::Premultiplied)) {
            image.premultiplied = int(parseFloat()) != 0;
        } else {
            return;
        }
    }
}

// A palette file's indices, kept with its picture for the lookups that read them.
void Parser::attachPaletteIndices(ImageMap& image) {
    if (!image.picture) return;
    const std::filesystem::path path = tokens_.resolve(image.fileName);
    const std::vector<PaletteEntry> palette = paletteOf(path);
    if (palette.empty()) return;
    // A PNG's stored indices, or else (GIF) the ones its colours tell.
    std::optional<std::vector<std::uint8_t>> stored = pngPaletteIndices(path);
    if (stored && stored->size() != image.picture->pixels.size()) stored.reset();
    image.paletteIndices = std::make_shared<const std::vector<std::uint8_t>>(
        stored ? std::move(*stored) : paletteIndices(*image.picture, palette));
}

// image_map { FILE [once] [interpolate N] [map_type N] [use_color|use_index] [filter all F|N, F]
// [transmit all F|N, F] ... }, and bump_map and image_pattern, which take fewer of these.
void Parser::parseImageMapBlock(ImageMap& image, const Token& keyword, double* bumpSize) {
    expect(TokenKind::LeftBrace, ("after '" + keyword.text + "'").c_str());
    parseImageFile(image);
    const bool isImageMap = keyword.is(Keyword::ImageMap);
    for (;;) {
        const Token& next = peek();
        if (!next.is(TokenKind::Keyword)) break;
        const Keyword item = next.keyword;
        if (item == Keyword::Once) {
            take();
            image.once = true;
        } else if (item == Keyword::Interpolate) {
            const Token token = take();
            image.interpolate = int(parseFloat());
            if (isImageMap && image.interpolate != 2 && image.interpolate != 3 && image.interpolate != 4)
                throw SceneError(token.location, "invalid interpolate value");
        } else if (item == Keyword::MapType) {
            const Token token = take();
            image.mapType = int(parseFloat());
            if (isImageMap && image.mapType != 0 && image.mapType != 1 && image.mapType != 2 && image.mapType != 5)
                throw SceneError(token.location, "invalid map_type value");
        } else if (item == Keyword::UseColor || item == Keyword::UseColour) {
            take();
            image.use = ImageMap::Use::Color;
        } else if (item == Keyword::UseIndex) {
            take();
            image.use = ImageMap::Use::Index;
        } else if (item == Keyword::UseAlpha && keyword.is(Keyword::ImagePattern)) {
            take();
            image.use = ImageMap::Use::Alpha;
        } else if (item == Keyword::BumpSize && bumpSize) {
            take();
            *bumpSize = parseFloat();
        } else if (item == Keyword::Repeat) {
            take();
            const glm::dvec2 repeat(parseVector());
            if (repeat.x <= 0 || repeat.y <= 0) throw SceneError(next.location, "zero or negative image repeat vector");
            image.repeat = repeat;
        } else if (item == Keyword::Offset) {
            take();
            image.offset = glm::dvec2(parseVector());
        } else if (isImageMap && (item == Keyword::Filter || item == Keyword::Transmit || item == Keyword::Alpha)) {
            const Token token = take();
            if (item == Keyword::Alpha) warn(token.location, "keyword 'alpha' discontinued; use 'filter' instead");
            const bool filter = item != Keyword::Transmit;
            if (accept(Keyword::All)) {
                (filter ? image.filterAll : image.transmitAll) = parseFloat();
            } else {
                const int index = int(parseFloat() + 0.01);
                acceptComma();
                (filter ? image.filterIndex : image.transmitIndex).emplace_back(index, parseFloat());
            }
        } else {
            break;
        }
    }
    expect(TokenKind::RightBrace, ("to close the " + keyword.text).c_str());
}

// ---------------------------------------------------------------------------------------------------
// Maps

// color_map { COLOR_MAP_IDENTIFIER | [V [,] COLOR] ... | [A, B COLOR COLOR] ... }
ColorMap Parser::parseColorMap() {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, ("after '" + keyword.text + "'").c_str());
    ColorMap map;
    if (auto named = acceptDeclared<ColorMap>("color_map")) {
        map = std::move(*named);
    } else {
        while (accept(TokenKind::LeftBracket)) {
            const double value = parseFloat();
            acceptComma();
            if (nextIsFloat()) {
                // The old form: [A B color C1 color C2] blends C1 at A to C2 at B.
                const double end = parseFloat();
                acceptComma();
                const Color first = parseColor();
                acceptComma();
                const Color second = parseColor();
                map.entries.push_back({value, first});
                map.entries.push_back({end, second});
            } else {
                map.entries.push_back({value, parseColor()});
            }
            expect(TokenKind::RightBracket, "to close the color_map entry");
        }
        if (map.entries.size() > 256) throw SceneError(keyword.location, "a color_map has at most 256 entries");
    }
    expect(TokenKind::RightBrace, ("to close the " + keyword.text).c_str());
    return map;
}

// pigment_map, density_map, normal_map, texture_map { IDENTIFIER | [V BODY] ... }
// Under average, an entry's value is a weight, and optional (1).
template <typename Map, typename Item, typename ReadItem>
Map Parser::parseBlendMap(const char* what, PatternKind owner, ReadItem readItem) {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, ("after '" + keyword.text + "'").c_str());
    Map map;
    if (auto named = acceptDeclared<Map>(what)) {
        map = std::move(*named);
    } else {
        while (accept(TokenKind::LeftBracket)) {
            const double value = owner != PatternKind::Average || nextIsFloat() ? parseFloat() : 1.0;
            acceptComma();
            map.entries.push_back({value, std::make_shared<const Item>(readItem())});
            expect(TokenKind::RightBracket, ("to close the " + keyword.text + " entry").c_str());
        }
    }
    expect(TokenKind::RightBrace, ("to close the " + keyword.text).c_str());
    return map;
}

PigmentMap Parser::parsePigmentMap(PatternKind owner) {
    return parseBlendMap<PigmentMap, Pigment>("pigment_map", owner, [this] {
        Pigment pigment = defaultTexture_->pigment;
        parsePigmentBody(pigment, PatternContext::Pigment);
        return pigment;
    });
}

DensityMap Parser::parseDensityMap(PatternKind owner) {
    return parseBlendMap<DensityMap, Pigment>("density_map", owner, [this] {
        Pigment density;
        parsePigmentBody(density, PatternContext::Density);
        return density;
    });
}

NormalMap Parser::parseNormalMap(PatternKind owner) {
    return parseBlendMap<NormalMap, Normal>("normal_map", owner, [this] {
        Normal normal = defaultTexture_->normal.value_or(Normal{});
        parseNormalBody(normal);
        return normal;
    });
}

TextureMap Parser::parseTextureMap(PatternKind owner) {
    return parseBlendMap<TextureMap, Texture>("texture_map", owner, [this] { return parseTextureBody(); });
}

// slope_map { SLOPE_MAP_IDENTIFIER | [V <HEIGHT, SLOPE>] ... }
SlopeMap Parser::parseSlopeMap() {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, "after 'slope_map'");
    SlopeMap map;
    if (auto named = acceptDeclared<SlopeMap>("slope_map")) {
        map = std::move(*named);
    } else {
        while (accept(TokenKind::LeftBracket)) {
            const double value = parseFloat();
            acceptComma();
            map.entries.push_back({value, glm::dvec2(parseVector())});
            expect(TokenKind::RightBracket, "to close the slope_map entry");
        }
    }
    expect(TokenKind::RightBrace, "to close the slope_map");
    return map;
}

// The map keyword at the next token, checked against the pattern (POV-Ray's messages).
void Parser::checkMapKeyword(const Token& token, const Pattern& pattern, PatternContext context) {
    const Keyword keyword = token.keyword;
    const bool colorMap = keyword == Keyword::ColorMap || keyword == Keyword::ColourMap;
    struct Allowed {
        Keyword keyword;
        PatternContext context;
        const char* where;
    };
    static constexpr Allowed allowed[] = {
        {Keyword::PigmentMap, PatternContext::Pigment, "pigment"},
        {Keyword::DensityMap, PatternContext::Density, "density"},
        {Keyword::SlopeMap, PatternContext::Normal, "normal"},
        {Keyword::NormalMap, PatternContext::Normal, "normal"},
        {Keyword::TextureMap, PatternContext::Texture, "texture"},
    };
    if (colorMap) {
        if (context != PatternContext::Pigment && context != PatternContext::Density) onlyIn(token, "pigment");
        if (takesNoMap(pattern.kind) || pattern.kind == PatternKind::Average)
            throw SceneError(token.location, "cannot use color_map with this pattern type");
        return;
    }
    for (const Allowed& a : allowed) {
        if (a.keyword != keyword) continue;
        if (context != a.context) onlyIn(token, a.where);
        const bool averageless = keyword == Keyword::SlopeMap;
        if (takesNoMap(pattern.kind) || (keyword == Keyword::NormalMap && pattern.kind == PatternKind::Facets) ||
            (averageless && pattern.kind == PatternKind::Average))
            notWith(token, "this pattern type");
    }
}

// ---------------------------------------------------------------------------------------------------
// Pigments and densities

void Parser::parsePigment(Pigment& pigment) {
    take();
    expect(TokenKind::LeftBrace, "after 'pigment'");
    parsePigmentBody(pigment, PatternContext::Pigment);
    expect(TokenKind::RightBrace, "to close the pigment");
}

// PIGMENT_BODY (and DENSITY_BODY): [IDENTIFIER] [PATTERN_TYPE [LIST]] [PATTERN_MODIFIERS]
void Parser::parsePigmentBody(Pigment& pigment, PatternContext context) {
    const bool density = context == PatternContext::Density;
    const SourceLocation start = peek().location;
    bool named = false, namedColor = false;
    if (peek().is(TokenKind::Identifier)) {
        // A declared pigment (Pigments[I] as well), or else the start of a colour expression.
        Token name = take();
        const Symbol* symbol = symbols_.lookup(name.text);
        // An array of colours starts a colour expression like a colour does: `Colors[I] * 0.5`.
        const auto holdsNumbers = [](const Value& value) {
            const auto& kind = value.array()->elementKind;
            return kind && (*kind == Value::Kind::Float || *kind == Value::Kind::Vector || *kind == Value::Kind::Color);
        };
        const bool isThing =
            symbol && symbol->value &&
            ((density ? declaredThing<Density>(*symbol->value) != nullptr : declaredThing<Pigment>(*symbol->value) != nullptr) ||
             (symbol->value->kind() == Value::Kind::Array && !holdsNumbers(*symbol->value)));
        if (isThing) {
            const Value value = parseIdentifierValue(name, false);
            if (!density && declaredThing<Pigment>(value)) {
                pigment = *declaredThing<Pigment>(value);
                named = true;
            } else if (density && declaredThing<Density>(value)) {
                pigment = declaredThing<Density>(value)->pigment;
                named = true;
            } else if (value.isNumeric()) {
                pigment.pattern.kind = PatternKind::Plain;
                pigment.color = value.asColor().toColor();
                named = namedColor = true;
            } else {
                throw SceneError(name.location, "'" + name.text + "' is a " + value.kindName() + ", not a " +
                                                    (density ? "density" : "pigment"));
            }
        } else {
            tokens_.unget(std::move(name));
        }
    }
    // A declared pigment may be given a new pattern; a colour is complete.
    const int listCount = namedColor ? -1 : parsePatternKind(pigment.pattern, context);
    if (listCount == -2 || (listCount == -1 && !named && !peek().is(TokenKind::RightBrace) &&
                            !peek().is(TokenKind::Keyword) && !peek().is(TokenKind::RightBracket))) {
        // A plain colour.
        pigment.pattern.kind = PatternKind::Plain;
        pigment.color = parseColor();
    } else if (pigment.pattern.kind == PatternKind::UvMapping) {
        Pigment inner = density ? Pigment{} : defaultTexture_->pigment;
        parsePigmentBody(inner, context);
        PigmentMap map;
        map.entries.push_back({0.0, std::make_shared<const Pigment>(std::move(inner))});
        pigment.map = std::move(map);
    } else if (listCount > 0) {
        parsePigmentList(pigment, listCount, context);
        if (pigment.pattern.kind == PatternKind::Object) expect(TokenKind::RightBrace, "to close the object pattern");
    }
    for (;;) {
        Transform step;
        if (parseTransformItem(step)) {
            transformPigment(pigment, step);
            continue;
        }
        const Token& token = peek();
        if (token.is(TokenKind::Keyword)) {
            const Keyword keyword = token.keyword;
            if (keyword == Keyword::ColorMap || keyword == Keyword::ColourMap || keyword == Keyword::PigmentMap ||
                keyword == Keyword::DensityMap || keyword == Keyword::NormalMap || keyword == Keyword::SlopeMap ||
                keyword == Keyword::TextureMap) {
                checkMapKeyword(token, pigment.pattern, context);
                if (keyword == Keyword::PigmentMap) pigment.map = parsePigmentMap(pigment.pattern.kind);
                else if (keyword == Keyword::DensityMap) pigment.map = parseDensityMap(pigment.pattern.kind);
                else pigment.map = parseColorMap();
                continue;
            }
            if (keyword == Keyword::QuickColor || keyword == Keyword::QuickColour) {
                const Token quick = take();
                if (context != PatternContext::Pigment) onlyIn(quick, "pigment");
                pigment.quickColor = parseColor();
                continue;
            }
            if (parsePatternModifier(pigment.pattern)) continue;
        }
        break;
    }
    checkPattern(pigment.pattern, start, !std::holds_alternative<std::monostate>(pigment.map));
    if (std::string part = unevaluatedPart(pigment); !part.empty())
        notRendered(start, (density ? "density " : "pigment ") + part);
}

// The list after checker, hexagon, brick...: pigment { } entries, or colours (density { } entries or
// colours in a density). Missing entries are the pattern's defaults.
void Parser::parsePigmentList(Pigment& pigment, int count, PatternContext context) {
    const Keyword itemKeyword = context == PatternContext::Density ? Keyword::Density : Keyword::Pigment;
    if (peek().is(itemKeyword)) {
        PigmentMap map;
        for (int i = 0; i < count && peek().is(itemKeyword); ++i) {
            take();
            expect(TokenKind::LeftBrace, "to open the list entry");
            Pigment item = context == PatternContext::Density ? Pigment{} : defaultTexture_->pigment;
            parsePigmentBody(item, context);
            expect(TokenKind::RightBrace, "to close the list entry");
            map.entries.push_back({double(i), std::make_shared<const Pigment>(std::move(item))});
            acceptComma();
        }
        if (context == PatternContext::Density) pigment.map = DensityMap{std::move(map.entries)};
        else pigment.map = std::move(map);
        return;
    }
    ColorMap map;
    for (int i = 0; i < count && nextIsExpression(); ++i) {
        map.entries.push_back({double(i), parseColor()});
        acceptComma();
    }
    if (map.entries.empty()) pigment.map = std::monostate{};
    else pigment.map = std::move(map);
}

// density { DENSITY_BODY }
void Parser::parseDensity(Pigment& density) {
    take();
    expect(TokenKind::LeftBrace, "after 'density'");
    parsePigmentBody(density, PatternContext::Density);
    expect(TokenKind::RightBrace, "to close the density");
}

// ---------------------------------------------------------------------------------------------------
// Normals

void Parser::parseNormal(Normal& normal) {
    take();
    expect(TokenKind::LeftBrace, "after 'normal'");
    parseNormalBody(normal);
    expect(TokenKind::RightBrace, "to close the normal");
}

// NORMAL_BODY: [IDENTIFIER] [PATTERN_TYPE [LIST]] [[,] BUMP_SIZE] [PATTERN_MODIFIERS]
void Parser::parseNormalBody(Normal& normal) {
    const SourceLocation start = peek().location;
    if (auto declared = acceptDeclared<Normal>("normal")) normal = std::move(*declared);
    const int listCount = parsePatternKind(normal.pattern, PatternContext::Normal, &normal);
    if (normal.pattern.kind == PatternKind::UvMapping && listCount == 1) {
        Normal inner = defaultTexture_->normal.value_or(Normal{});
        parseNormalBody(inner);
        NormalMap map;
        map.entries.push_back({0.0, std::make_shared<const Normal>(std::move(inner))});
        normal.map = std::move(map);
    } else if (listCount > 0) {
        NormalMap map;
        for (int i = 0; i < listCount && peek().is(Keyword::Normal); ++i) {
            Normal item = defaultTexture_->normal.value_or(Normal{});
            parseNormal(item);
            map.entries.push_back({double(i), std::make_shared<const Normal>(std::move(item))});
            acceptComma();
        }
        if (!map.entries.empty()) normal.map = std::move(map);
        else normal.map = std::monostate{};
        if (normal.pattern.kind == PatternKind::Object) expect(TokenKind::RightBrace, "to close the object pattern");
        normal.accuracy = 0.02;
    }
    acceptComma();
    if (nextIsFloat()) normal.amount = parseFloat();
    for (;;) {
        Transform step;
        if (parseTransformItem(step)) {
            transformNormal(normal, step);
            continue;
        }
        const Token& token = peek();
        if (token.is(TokenKind::Keyword)) {
            const Keyword keyword = token.keyword;
            if (keyword == Keyword::ColorMap || keyword == Keyword::ColourMap || keyword == Keyword::PigmentMap ||
                keyword == Keyword::DensityMap || keyword == Keyword::NormalMap || keyword == Keyword::SlopeMap ||
                keyword == Keyword::TextureMap) {
                checkMapKeyword(token, normal.pattern, PatternContext::Normal);
                if (keyword == Keyword::NormalMap) normal.map = parseNormalMap(normal.pattern.kind);
                else normal.map = parseSlopeMap();
                continue;
            }
            if (keyword == Keyword::QuickColor || keyword == Keyword::QuickColour) onlyIn(token, "pigment");
            if (parsePatternModifier(normal.pattern, &normal)) continue;
        }
        break;
    }
    checkPattern(normal.pattern, start, !std::holds_alternative<std::monostate>(normal.map));
    if (std::string part = unevaluatedPart(normal); !part.empty()) notRendered(start, "normal " + part);
}

// ---------------------------------------------------------------------------------------------------
// Finishes

void Parser::parseFinish(Finish& finish) {
    take();
    expect(TokenKind::LeftBrace, "after 'finish'");
    if (auto declared = acceptDeclared<Finish>("finish")) finish = std::move(*declared);  // Finishes[I] as well
    // `albedo` asks for the value as total rather than peak reflectance: POV-Ray rescales it once the
    // block is read, by the brilliance, phong_size and roughness in effect then.
    bool diffuseAlbedo = false, phongAlbedo = false, specularAlbedo = false;
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) break;
        const Keyword item = token.kind == TokenKind::Keyword ? token.keyword : Keyword::None;
        switch (item) {
        case Keyword::Ambient: finish.ambient = parseColor().rgb; break;
        case Keyword::Emission: finish.emission = parseColor().rgb; break;
        case Keyword::Diffuse:
            diffuseAlbedo = accept(Keyword::Albedo) || diffuseAlbedo;
            finish.diffuse = parseFloat();
            if (peekOperator().is(TokenKind::Comma)) {
                takeRaw();
                finish.backsideDiffuse = parseFloat();
            }
            break;
        case Keyword::Brilliance: finish.brilliance = parseFloat(); break;
        case Keyword::Phong: phongAlbedo = accept(Keyword::Albedo) || phongAlbedo; finish.phong = parseFloat(); break;
        case Keyword::PhongSize: finish.phongSize = parseFloat(); break;
        case Keyword::Specular:
            specularAlbedo = accept(Keyword::Albedo) || specularAlbedo;
            finish.specular = parseFloat();
            break;
        case Keyword::Roughness:
            finish.roughness = parseFloat();
            if (finish.roughness == 0.0) warn(token.location, "Zero roughness used.");
            break;
        case Keyword::Metallic: finish.metallic = beginsFloat(peekOperator()) ? parseFloat() : 1.0; break;
        case Keyword::Crand: finish.crand = parseFloat(); notRendered(token.location, "finish crand"); break;
        case Keyword::ConserveEnergy:
            finish.conserveEnergy = beginsFloat(peekOperator()) ? parseCondition() : true;
            break;
        case Keyword::Reflection: parseReflection(finish.reflection); break;
        case Keyword::ReflectionExponent: finish.reflection.exponent = parseFloat(); break;
        case Keyword::Irid: parseIridescence(finish); break;
        case Keyword::Subsurface: parseSubsurface(finish); notRendered(token.location, "finish subsurface"); break;
        case Keyword::Ior:
            finish.legacyIor = parseFloat();
            warn(token.location, "index of refraction value should be specified in 'interior { }'");
            break;
        case Keyword::Caustics:
            finish.legacyCaustics = parseFloat();
            warn(token.location, "caustics value should be specified in 'interior { }'");
            break;
        case Keyword::Refraction:
            finish.legacyRefraction = parseFloat();
            warn(token.location, "refraction value unnecessary to turn on refraction; use fade_power and "
                                 "fade_distance in 'interior { }' to attenuate");
            break;
        default: reject(token, "a finish item or '}'");
        }
    }
    if (diffuseAlbedo) {
        finish.diffuse *= (finish.brilliance + 1.0) / 2.0;
        finish.backsideDiffuse *= (finish.brilliance + 1.0) / 2.0;
    }
    if (phongAlbedo) finish.phong *= (finish.phongSize + 1.0) / 2.0;
    if (specularAlbedo) {
        const double exponent = finish.roughness != 0.0 ? 1.0 / finish.roughness : 0.0;
        finish.specular *= (exponent + 2.0) / (4.0 * (2.0 - std::pow(2.0, -exponent / 2.0)));
    }
}

// reflection COLOR | reflection { MIN [,] [MAX] [fresnel B] [falloff F] [exponent F] [metallic F] }
void Parser::parseReflection(Reflection& reflection) {
    if (!peek().is(TokenKind::LeftBrace)) {
        // The old form is plain: it also turns fresnel off and the falloff back to 1.
        reflection.minimum = reflection.maximum = parseColor().rgb;
        reflection.falloff = 1.0;
        reflection.fresnel = false;
        return;
    }
    take();
    reflection.minimum = parseColor().rgb;
    if (peekOperator().is(TokenKind::Comma)) takeRaw();
    const bool hasMaximum = nextIsExpression();
    reflection.maximum = hasMaximum ? parseColor().rgb : reflection.minimum;
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) return;
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::Fresnel:
            reflection.fresnel = beginsFloat(peekOperator()) ? parseCondition() : true;
            // Fresnel with one colour reflects from nothing head-on up to that colour at grazing angles.
            if (!hasMaximum && reflection.fresnel) reflection.minimum = glm::dvec3(0.0);
            break;
        case Keyword::Falloff: reflection.falloff = parseFloat(); break;
        case Keyword::Exponent: reflection.exponent = parseFloat(); break;
        case Keyword::Metallic: reflection.metallic = beginsFloat(peekOperator()) ? parseFloat() : 1.0; break;
        default: reject(token, "a reflection item or '}'");
        }
    }
}

// irid { AMOUNT [thickness F] [turbulence F] }
void Parser::parseIridescence(Finish& finish) {
    expect(TokenKind::LeftBrace, "after 'irid'");
    Iridescence irid = finish.iridescence.value_or(Iridescence{});
    irid.amount = parseFloat();
    for (;;) {
        if (accept(Keyword::Thickness)) irid.thickness = parseFloat();
        else if (accept(Keyword::Turbulence)) irid.turbulence = parseVector().x;
        else break;
    }
    expect(TokenKind::RightBrace, "to close the irid");
    finish.iridescence = irid;
}

// subsurface { [translucency COLOR] [anisotropy COLOR] }
void Parser::parseSubsurface(Finish& finish) {
    expect(TokenKind::LeftBrace, "after 'subsurface'");
    Subsurface subsurface = finish.subsurface.value_or(Subsurface{});
    for (;;) {
        if (accept(Keyword::Translucency)) subsurface.translucency = parseColor().rgb;
        else if (accept(Keyword::Anisotropy)) subsurface.anisotropy = parseColor().rgb;
        else break;
    }
    expect(TokenKind::RightBrace, "to close the subsurface");
    finish.subsurface = subsurface;
}

// ---------------------------------------------------------------------------------------------------
// Textures

void Parser::parseTexture(Texture& texture) {
    take();
    expect(TokenKind::LeftBrace, "after 'texture'");
    texture = parseTextureBody();
    expect(TokenKind::RightBrace, "to close the texture");
}

Texture Parser::parseLayeredTextures() {
    Texture texture;
    parseTexture(texture);
    while (peekOperator().is(Keyword::Texture)) {
        const SourceLocation where = peek().location;
        Texture layer;
        parseTexture(layer);
        addLayer(texture, std::move(layer), where);
    }
    return texture;
}

// TEXTURE_BODY, as POV-Ray 3.7 reads it: a plain texture (an identifier, pigment, normal, finish and
// transformations, each changing a copy of the default texture or of the identifier's), or if none of
// those came, tiles, material_map or a pattern with a texture_map. `texture { }` is the default texture.
Texture Parser::parseTextureBody() {
    const SourceLocation start = peek().location;
    Texture texture = *defaultTexture_;
    bool modified = false;
    if (auto declared = acceptDeclared<Texture>("texture")) {
        texture = std::move(*declared);
        modified = true;
    }
    if (texture.top().isPlain()) {
        // Bare pigment, normal and finish identifiers: old syntax for texture { pigment { P } }.
        for (;;) {
            if (auto pigment = acceptDeclared<Pigment>("pigment")) texture.top().pigment = std::move(*pigment);
            else if (auto normal = acceptDeclared<Normal>("normal")) texture.top().normal = std::move(*normal);
            else if (auto finish = acceptDeclared<Finish>("finish")) texture.top().finish = std::move(*finish);
            else break;
            modified = true;
        }
        for (;;) {
            Transform step;
            if (parseTransformItem(step)) {
                transformTexture(texture, step);
                modified = true;
                continue;
            }
            const Token& token = peek();
            if (token.is(Keyword::Pigment)) {
                parsePigment(texture.top().pigment);
            } else if (token.is(Keyword::Normal)) {
                Normal& normal = texture.top().normal.emplace(texture.top().normal.value_or(Normal{}));
                parseNormal(normal);
            } else if (token.is(Keyword::Finish)) {
                parseFinish(texture.top().finish);
            } else if (token.is(Keyword::NoBumpScale)) {
                take();
                continue;
            } else {
                break;
            }
            modified = true;
        }
    } else {
        parseTextureTransforms(texture);
    }
    if (modified) return texture;

    if (peek().is(Keyword::Tiles)) {
        Texture tiles = parseTiles();
        parseTextureTransforms(tiles);
        return tiles;
    }
    if (peek().is(Keyword::MaterialMap)) {
        Texture map = parseMaterialMap();
        parseTextureTransforms(map);
        return map;
    }
    Texture patterned;
    patterned.pattern.kind = PatternKind::None;
    const int listCount = parsePatternKind(patterned.pattern, PatternContext::Texture);
    if (patterned.pattern.kind == PatternKind::UvMapping) {
        patterned.map.entries.push_back({0.0, std::make_shared<const Texture>(parseTextureBody())});
    } else if (listCount > 0) {
        for (int i = 0; i < listCount && peek().is(Keyword::Texture); ++i) {
            Texture item;
            parseTexture(item);
            patterned.map.entries.push_back({double(i), std::make_shared<const Texture>(std::move(item))});
            acceptComma();
        }
        if (patterned.pattern.kind == PatternKind::Object) expect(TokenKind::RightBrace, "to close the object pattern");
    }
    const bool listed = listCount > 0;
    for (;;) {
        Transform step;
        if (parseTransformItem(step)) {
            transformTexture(patterned, step);
            continue;
        }
        const Token& token = peek();
        if (token.is(TokenKind::Keyword)) {
            const Keyword keyword = token.keyword;
            if (keyword == Keyword::ColorMap || keyword == Keyword::ColourMap || keyword == Keyword::PigmentMap ||
                keyword == Keyword::DensityMap || keyword == Keyword::NormalMap || keyword == Keyword::SlopeMap ||
                keyword == Keyword::TextureMap) {
                checkMapKeyword(token, patterned.pattern, PatternContext::Texture);
                patterned.map = parseTextureMap(patterned.pattern.kind);
                continue;
            }
            if (keyword == Keyword::QuickColor || keyword == Keyword::QuickColour) onlyIn(token, "pigment");
            if (parsePatternModifier(patterned.pattern)) continue;
        }
        break;
    }
    if (patterned.pattern.kind == PatternKind::None) return *defaultTexture_;
    checkPattern(patterned.pattern, start, !patterned.map.entries.empty() || listed);
    if (patterned.map.entries.empty() && !listed && patterned.pattern.kind != PatternKind::UvMapping)
        throw SceneError(start, "patterned texture must have texture_map");
    if (std::string part = unevaluatedPart(patterned.pattern); !part.empty()) notRendered(start, "texture " + part);
    return patterned;
}

// Transformations (and no_bump_scale) after a texture identifier, tiles or material_map.
void Parser::parseTextureTransforms(Texture& texture) {
    for (;;) {
        Transform step;
        if (parseTransformItem(step)) transformTexture(texture, step);
        else if (!accept(Keyword::NoBumpScale)) return;
    }
}

// tiles { TEXTURE... tile2 TEXTURE... }: layered textures on the first and second tiles of a checker.
Texture Parser::parseTiles() {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, "after 'tiles'");
    auto readTile = [this]() -> std::shared_ptr<const Texture> {
        if (!peek().is(Keyword::Texture)) return nullptr;
        return std::make_shared<const Texture>(parseLayeredTextures());
    };
    Texture tiles;
    tiles.pattern.kind = PatternKind::Tiles;
    auto first = readTile();
    if (!first) throw SceneError(keyword.location, "first texture missing from tiles");
    const Token tile2 = take();
    if (!tile2.is(Keyword::Tile2)) unexpected(tile2, "'tile2'");
    auto second = readTile();
    // As in POV-Ray: entry 1 is the first tile, entry 0 the second.
    tiles.map.entries.push_back({0.0, second});
    tiles.map.entries.push_back({1.0, first});
    expect(TokenKind::RightBrace, "to close the tiles");
    return tiles;
}

// material_map { FILE [once] [interpolate N] [map_type N] [repeat UV] [offset UV] TEXTURE... }
Texture Parser::parseMaterialMap() {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, "after 'material_map'");
    Texture texture;
    texture.pattern.kind = PatternKind::MaterialMap;
    ImageMap& image = texture.pattern.parameters.edit().image;
    parseImageFile(image);
    image.use = ImageMap::Use::Index;
    attachPaletteIndices(image);
    for (;;) {
        if (accept(Keyword::Once)) image.once = true;
        else if (accept(Keyword::Interpolate)) image.interpolate = int(parseFloat());
        else if (accept(Keyword::MapType)) image.mapType = int(parseFloat());
        else if (accept(Keyword::Repeat)) image.repeat = glm::dvec2(parseVector());
        else if (accept(Keyword::Offset)) image.offset = glm::dvec2(parseVector());
        else break;
    }
    if (!peek().is(Keyword::Texture)) unexpected(peek(), "a texture in the material_map");
    for (int i = 0; peek().is(Keyword::Texture); ++i) {
        Texture material;
        parseTexture(material);
        texture.map.entries.push_back({double(i), std::make_shared<const Texture>(std::move(material))});
    }
    expect(TokenKind::RightBrace, "to close the material_map");
    return texture;
}

// ---------------------------------------------------------------------------------------------------
// Interiors, media and materials

// interior { [IDENTIFIER] [ior F] [dispersion F] [dispersion_samples N] [caustics F] [fade_color C]
//            [fade_distance F] [fade_power F] [media { }...] }
void Parser::parseInterior(Interior& interior) {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, "after 'interior'");
    if (auto declared = acceptDeclared<Interior>("interior")) interior = std::move(*declared);
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) break;
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::Ior: interior.ior = parseFloat(); break;
        case Keyword::Dispersion:
            interior.dispersion = parseFloat();
            break;
        case Keyword::DispersionSamples:
            interior.dispersionSamples = int(parseFloat());
            if (interior.dispersionSamples < 2) throw SceneError(token.location, "dispersion samples minimum is 2");
            break;
        case Keyword::Caustics:
            interior.caustics = parseFloat();
            break;
        case Keyword::FadeColor: case Keyword::FadeColour: interior.fadeColor = parseColor().rgb; break;
        case Keyword::FadeDistance: interior.fadeDistance = parseFloat(); break;
        case Keyword::FadePower: interior.fadePower = parseFloat(); break;
        case Keyword::Media: {
            tokens_.unget(Token(token));
            Media media;
            parseMedia(media);
            interior.media.push_back(std::move(media));
            break;
        }
        case Keyword::Refraction:
            parseFloat();
            warn(token.location, "refraction value unnecessary to turn on refraction; use fade_power and "
                                 "fade_distance to attenuate");
            break;
        default: reject(token, "an interior item or '}'");
        }
    }
}

// media { [IDENTIFIER] [method N] [intervals N] [samples MIN [, MAX]] [confidence F] [variance F]
//         [ratio F] [jitter F] [aa_level N] [aa_threshold F] [collect B] [absorption C] [emission C]
//         [scattering { TYPE, C [eccentricity F] [extinction F] }] [density { }...] [TRANSFORMATIONS] }
void Parser::parseMedia(Media& media) {
    take();
    expect(TokenKind::LeftBrace, "after 'media'");
    if (auto declared = acceptDeclared<Media>("media")) media = std::move(*declared);
    for (;;) {
        Transform step;
        if (parseTransformItem(step)) {
            transformMedia(media, step);
            continue;
        }
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) break;
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::Intervals:
            media.intervals = int(parseFloat());
            if (media.intervals < 1) throw SceneError(token.location, "at least one interval is needed in media");
            break;
        case Keyword::Samples:
            media.minimumSamples = int(parseFloat());
            media.maximumSamples = media.minimumSamples;
            acceptComma();
            if (nextIsFloat()) media.maximumSamples = int(parseFloat());
            if (media.minimumSamples < 1)
                throw SceneError(token.location, "at least one sample per interval is needed in media");
            if (media.maximumSamples < media.minimumSamples)
                throw SceneError(token.location, "maximum number of samples per interval smaller than minimum number");
            break;
        case Keyword::Method:
            media.method = int(parseFloat());
            if (media.method < 1 || media.method > 3) throw SceneError(token.location, "sample method choices are 1, 2, or 3");
            break;
        case Keyword::Jitter: media.jitter = parseFloat(); break;
        case Keyword::AaThreshold:
            media.aaThreshold = parseFloat();
            if (media.aaThreshold <= 0) throw SceneError(token.location, "aa_threshold in media must be greater than zero");
            break;
        case Keyword::AaLevel:
            media.aaLevel = int(parseFloat());
            if (media.aaLevel < 1) throw SceneError(token.location, "aa_level in media must be at least one");
            break;
        case Keyword::Collect: media.collect = nextIsFloat() ? parseFloat() > 0.0 : true; break;
        case Keyword::Absorption: media.absorption = parseColor().rgb; break;
        case Keyword::Emission: media.emission = parseColor().rgb; break;
        case Keyword::Scattering: {
            expect(TokenKind::LeftBrace, "after 'scattering'");
            media.hasScattering = true;
            media.scattering.type = int(parseFloat());
            if (media.scattering.type < 1 || media.scattering.type > 5)
                warn(token.location, "unknown atmospheric scattering type");
            acceptComma();
            media.scattering.color = parseColor().rgb;
            for (;;) {
                if (peek().is(Keyword::Eccentricity)) {
                    const Token eccentricity = take();
                    if (media.scattering.type != 5)
                        throw SceneError(eccentricity.location, "eccentricity cannot be used with this scattering type");
                    media.scattering.eccentricity = parseFloat();
                } else if (accept(Keyword::Extinction)) {
                    media.scattering.extinction = parseFloat();
                } else {
                    break;
                }
            }
            expect(TokenKind::RightBrace, "to close the scattering");
            break;
        }
        case Keyword::Confidence:
            media.confidence = parseFloat();
            if (media.confidence < 0 || media.confidence >= 1) throw SceneError(token.location, "illegal confidence value in media");
            break;
        case Keyword::Variance: media.variance = parseFloat(); break;
        case Keyword::Ratio: media.ratio = parseFloat(); break;
        case Keyword::Density: {
            tokens_.unget(Token(token));
            Pigment density;
            parseDensity(density);
            media.densities.push_back(std::move(density));
            break;
        }
        default: reject(token, "a media item or '}'");
        }
    }
}

// material { [IDENTIFIER] [texture { }...] [interior_texture { }...] [interior { }] [TRANSFORMATIONS] }
void Parser::parseMaterial(Material& material) {
    take();
    expect(TokenKind::LeftBrace, "after 'material'");
    auto link = [this](auto& onto, Texture layer) {
        if (onto) addLayer(*onto, std::move(layer), peek().location);
        else onto = std::move(layer);
    };
    if (auto declared = acceptDeclared<Material>("material")) {
        if (declared->texture) link(material.texture, *declared->texture);
        if (declared->interiorTexture) link(material.interiorTexture, *declared->interiorTexture);
        material.interior = declared->interior;
    }
    for (;;) {
        Transform step;
        if (parseTransformItem(step)) {
            if (material.texture) transformTexture(*material.texture, step);
            if (material.interior) transformInterior(*material.interior, step);
            continue;
        }
        const Token& token = peek();
        if (token.is(Keyword::Texture)) {
            Texture texture;
            parseTexture(texture);
            link(material.texture, std::move(texture));
        } else if (token.is(Keyword::InteriorTexture)) {
            take();
            expect(TokenKind::LeftBrace, "after 'interior_texture'");
            link(material.interiorTexture, parseTextureBody());
            expect(TokenKind::RightBrace, "to close the interior_texture");
        } else if (token.is(Keyword::Interior)) {
            Interior& interior = material.interior.emplace(material.interior.value_or(Interior{}));
            parseInterior(interior);
        } else {
            break;
        }
    }
    expect(TokenKind::RightBrace, "to close the material");
}

// ---------------------------------------------------------------------------------------------------
// On objects

// The object modifiers of appearance: texture, pigment, normal, finish, interior, interior_texture,
// material. False if the next token is none of them.
bool Parser::parseAppearanceModifier(SceneObject& object) {
    const Token& token = peek();
    if (!token.is(TokenKind::Keyword)) return false;
    // pigment, normal and finish change the top layer of the object's texture, which a patterned
    // texture cannot take: they start a new plain layer over it.
    auto plainTop = [&]() -> Texture& {
        if (!object.hasTexture) {
            object.texture = defaultTexture_;
            object.hasTexture = true;
        } else if (!object.texture->top().isPlain()) {
            addLayer(object.texture.edit(), *defaultTexture_, token.location);
        }
        return object.texture.edit().top();
    };
    switch (token.keyword) {
    case Keyword::Texture: {
        const SourceLocation where = token.location;
        Texture texture;
        parseTexture(texture);
        if (object.hasTexture) {
            addLayer(object.texture.edit(), std::move(texture), where);
        } else {
            object.texture = std::move(texture);
            object.hasTexture = true;
        }
        return true;
    }
    case Keyword::Pigment: parsePigment(plainTop().pigment); return true;
    case Keyword::Finish: parseFinish(plainTop().finish); return true;
    case Keyword::Normal: {
        Texture& top = plainTop();
        Normal& normal = top.normal.emplace(top.normal.value_or(Normal{}));
        parseNormal(normal);
        return true;
    }
    case Keyword::Interior: {
        Interior& interior = object.interior.emplace(object.interior.value_or(Interior{}));
        parseInterior(interior);
        return true;
    }
    case Keyword::InteriorTexture: {
        const Token keyword = take();
        if (!object.hasTexture) throw SceneError(keyword.location, "Interior texture requires an exterior texture.");
        expect(TokenKind::LeftBrace, "after 'interior_texture'");
        Texture texture = parseTextureBody();
        expect(TokenKind::RightBrace, "to close the interior_texture");
        if (object.interiorTexture) addLayer(*object.interiorTexture, std::move(texture), keyword.location);
        else object.interiorTexture = std::move(texture);
        return true;
    }
    case Keyword::Material: {
        Material material;
        if (object.hasTexture) material.texture = *object.texture;
        material.interiorTexture = object.interiorTexture;
        material.interior = object.interior;
        parseMaterial(material);
        if (material.texture) {
            object.texture = std::move(*material.texture);
            object.hasTexture = true;
        }
        object.interiorTexture = std::move(material.interiorTexture);
        object.interior = std::move(material.interior);
        return true;
    }
    default: return false;
    }
}

// A transformation of an object moves its appearance too: the textures given so far and its interior.
// A uv-mapped object's textures stay where they are: they follow the surface's coordinates already.
void Parser::moveObject(SceneObject& object, const Transform& step, Keyword kind) {
    placeShape(object, step, kind);
    if (object.hasTexture && !object.uvMapping) transformTexture(object.texture.edit(), step);
    if (object.interiorTexture && !object.uvMapping) transformTexture(*object.interiorTexture, step);
    if (object.interior) transformInterior(*object.interior, step);
}

// #declare's right-hand side for the texture grammar's things; nullopt if the next token starts none.
std::optional<Value> Parser::parseDeclaredAppearance() {
    const Token& next = peek();
    if (!next.is(TokenKind::Keyword)) return std::nullopt;
    switch (next.keyword) {
    case Keyword::Texture: return makeThing(parseLayeredTextures());
    case Keyword::Pigment: {
        Pigment pigment = defaultTexture_->pigment;
        parsePigment(pigment);
        return makeThing(std::move(pigment));
    }
    case Keyword::Finish: {
        Finish finish = defaultTexture_->finish;
        parseFinish(finish);
        return makeThing(std::move(finish));
    }
    case Keyword::Normal: {
        Normal normal = defaultTexture_->normal.value_or(Normal{});
        parseNormal(normal);
        return makeThing(std::move(normal));
    }
    case Keyword::Interior: {
        Interior interior;
        parseInterior(interior);
        return makeThing(std::move(interior));
    }
    case Keyword::Media: {
        Media media;
        parseMedia(media);
        return makeThing(std::move(media));
    }
    case Keyword::Density: {
        Density density;
        parseDensity(density.pigment);
        return makeThing(std::move(density));
    }
    case Keyword::Material: {
        Material material;
        parseMaterial(material);
        return makeThing(std::move(material));
    }
    case Keyword::ColorMap: case Keyword::ColourMap: return makeThing(parseColorMap());
    case Keyword::PigmentMap: return makeThing(parsePigmentMap());
    case Keyword::DensityMap: return makeThing(parseDensityMap());
    case Keyword::NormalMap: return makeThing(parseNormalMap());
    case Keyword::SlopeMap: return makeThing(parseSlopeMap());
    case Keyword::TextureMap: return makeThing(parseTextureMap());
    default: return std::nullopt;
    }
}

}  // namespace povtrace
