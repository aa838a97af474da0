// The shape rules of the grammar: one member function per shape, each reading from the shape's keyword
// through its own items (the ones POV-Ray takes only before the object modifiers, such as `open`).
// parseObject() then reads the modifiers and the closing '}'.
//
// Parse-time checks follow POV-Ray 3.7 and say what it says, so that a scene fails or warns where it
// does there ("Degenerate cone/cylinder.", "Linear prism not closed. Closing it.", ...).

#include "parser/parser.h"

#include "geometry/blob_surface.h"
#include "geometry/parametric_hits.h"
#include "geometry/shape_hits.h"
#include "geometry/spline_segment.h"
#include "geometry/text.h"
#include "image/image_io.h"
#include "parser/height_grids.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON, below which it calls a length zero.
constexpr double kEpsilon = 1e-10;

// POV-Ray keeps a smooth triangle's corner normals as unit vectors, so that each counts alike in the
// blend across the triangle; a zero normal stays zero (mesh2 replaces it, see parseMesh2).
constexpr double kZeroNormal = 1e-10;  // POV-Ray's EPSILON: below it on every axis a mesh2 normal is zero

glm::dvec3 unitCornerNormal(const glm::dvec3& n) { return glm::dot(n, n) > 0.0 ? glm::normalize(n) : n; }

bool degenerateTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 normal = glm::cross(b - a, c - a);
    return std::abs(normal.x) < kEpsilon && std::abs(normal.y) < kEpsilon && std::abs(normal.z) < kEpsilon;
}

// The characters of a scene string. Scenes write UTF-8 (POV-Ray 3.7's default charset); a byte that
// does not start a valid sequence stands for itself.
std::u32string decodeUtf8(const std::string& text) {
    std::u32string result;
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char lead = static_cast<unsigned char>(text[i]);
        const int length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
        bool valid = length > 0 && i + length <= text.size();
        char32_t code = length == 1 ? lead : length == 2 ? lead & 0x1F : length == 3 ? lead & 0x0F : lead & 0x07;
        for (int k = 1; valid && k < length; ++k) {
            const unsigned char next = static_cast<unsigned char>(text[i + k]);
            valid = (next >> 6) == 0x2;
            code = (code << 6) | (next & 0x3F);
        }
        if (!valid) {
            result.push_back(lead);
            ++i;
            continue;
        }
        result.push_back(code);
        i += length;
    }
    return result;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------
// Shared pieces

Parser::ShapeRule Parser::shapeRule(Keyword keyword) {
    static const std::map<Keyword, ShapeRule> rules = {
        {Keyword::BicubicPatch, &Parser::parseBicubicPatch}, {Keyword::Blob, &Parser::parseBlob},
        {Keyword::Box, &Parser::parseBox}, {Keyword::Cone, &Parser::parseCone},
        {Keyword::Cubic, &Parser::parsePolynomial}, {Keyword::Cylinder, &Parser::parseCylinder},
        {Keyword::Disc, &Parser::parseDisc}, {Keyword::HeightField, &Parser::parseHeightField},
        {Keyword::Isosurface, &Parser::parseIsosurface}, {Keyword::JuliaFractal, &Parser::parseJuliaFractal},
        {Keyword::Lathe, &Parser::parseLathe}, {Keyword::Mesh, &Parser::parseMesh},
        {Keyword::Mesh2, &Parser::parseMesh2}, {Keyword::Ovus, &Parser::parseOvus},
        {Keyword::Parametric, &Parser::parseParametric}, {Keyword::Plane, &Parser::parsePlane},
        {Keyword::Poly, &Parser::parsePolynomial}, {Keyword::Polygon, &Parser::parsePolygon},
        {Keyword::Polynomial, &Parser::parsePolynomialTerms}, {Keyword::Prism, &Parser::parsePrism},
        {Keyword::Quadric, &Parser::parseQuadric}, {Keyword::Quartic, &Parser::parsePolynomial},
        {Keyword::SmoothTriangle, &Parser::parseSmoothTriangle}, {Keyword::Sor, &Parser::parseSor},
        {Keyword::Sphere, &Parser::parseSphere}, {Keyword::SphereSweep, &Parser::parseSphereSweep},
        {Keyword::Superellipsoid, &Parser::parseSuperellipsoid}, {Keyword::Text, &Parser::parseText},
        {Keyword::Torus, &Parser::parseTorus}, {Keyword::Triangle, &Parser::parseTriangle},
    };
    const auto found = rules.find(keyword);
    return found == rules.end() ? nullptr : found->second;
}

Token Parser::beginShape() {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, ("after '" + keyword.text + "'").c_str());
    return keyword;
}

glm::dvec2 Parser::parseUvVector() {
    const SourceLocation where = peek().location;
    const Value v = parseExpression();
    if (!v.isNumeric()) throw SceneError(where, "expected a 2-d vector, found a " + v.kindName());
    const VectorValue uv = v.asVector(2);
    return {uv[0], uv[1]};
}

int Parser::parseCount(const char* what) {
    const SourceLocation where = peek().location;
    const double count = parseFloat();
    if (count < 0 || count > 1e8) throw SceneError(where, std::string("impossible number of ") + what);
    return int(count);
}

// A switch written as a bare keyword or followed by a boolean: `hierarchy`, `hierarchy off`.
bool Parser::parseOptionalSwitch() { return beginsFloat(peekOperator()) ? parseCondition() : true; }

// ---------------------------------------------------------------------------------------------------
// Simple shapes

Shape Parser::parseSphere() {
    beginShape();
    Sphere sphere;
    sphere.center = parseVector();
    acceptComma();
    sphere.radius = parseFloat();
    return sphere;
}

Shape Parser::parsePlane() {
    beginShape();
    Plane plane;
    const Token normalToken = peek();
    plane.normal = parseVector();
    const double length = glm::length(plane.normal);
    if (length == 0) throw SceneError(normalToken.location, "degenerate plane normal");
    acceptComma();
    // The distance is measured along the normal made unit length: plane { <0, 2, 0>, 1 } lies at
    // y = 1 (found by experiment with POV-Ray's trace()).
    plane.distance = parseFloat();
    plane.normal /= length;
    return plane;
}

Shape Parser::parseBox() {
    beginShape();
    const glm::dvec3 a = parseVector();
    acceptComma();
    const glm::dvec3 b = parseVector();
    return Box{glm::min(a, b), glm::max(a, b)};
}

Shape Parser::parseCylinder() {
    const Token keyword = beginShape();
    Cylinder cylinder;
    cylinder.base = parseVector();
    acceptComma();
    cylinder.cap = parseVector();
    acceptComma();
    cylinder.radius = parseFloat();
    cylinder.open = accept(Keyword::Open);
    if (glm::length(cylinder.cap - cylinder.base) < kEpsilon)
        throw SceneError(keyword.location, "Degenerate cylinder, base point = apex point.");
    return cylinder;
}

Shape Parser::parseCone() {
    const Token keyword = beginShape();
    Cone cone;
    cone.base = parseVector();
    acceptComma();
    cone.baseRadius = parseFloat();
    acceptComma();
    cone.cap = parseVector();
    acceptComma();
    cone.capRadius = parseFloat();
    cone.open = accept(Keyword::Open);
    if (glm::length(cone.cap - cone.base) < kEpsilon) throw SceneError(keyword.location, "Degenerate cone/cylinder.");
    return cone;
}

Shape Parser::parseDisc() {
    beginShape();
    Disc disc;
    disc.center = parseVector();
    acceptComma();
    const Token normalToken = peek();
    const glm::dvec3 normal = parseVector();
    acceptComma();
    disc.radius = parseFloat();
    if (peekOperator().is(TokenKind::Comma)) {
        takeRaw();
        disc.holeRadius = parseFloat();
    }
    const double length = glm::length(normal);
    if (length < kEpsilon) throw SceneError(normalToken.location, "degenerate disc normal");
    disc.normal = normal / length;
    return disc;
}

Shape Parser::parseTorus() {
    beginShape();
    Torus torus;
    torus.majorRadius = parseFloat();
    acceptComma();
    torus.minorRadius = parseFloat();
    return torus;
}

Shape Parser::parseTriangle() {
    const Token keyword = beginShape();
    Triangle triangle;
    for (int i = 0; i < 3; ++i) {
        triangle.corners[i] = parseVector();
        if (i < 2) acceptComma();
    }
    const auto& c = triangle.corners;
    if (degenerateTriangle(c[0], c[1], c[2])) warn(keyword.location, "Degenerate triangle. Please remove.");
    return triangle;
}

Shape Parser::parseSmoothTriangle() {
    const Token keyword = beginShape();
    SmoothTriangle triangle;
    for (int i = 0; i < 3; ++i) {
        triangle.corners[i] = parseVector();
        acceptComma();
        triangle.normals[i] = unitCornerNormal(parseVector());
        if (i < 2) acceptComma();
    }
    const auto& c = triangle.corners;
    if (degenerateTriangle(c[0], c[1], c[2]) || !cornerNormalsAgree(triangle))
        warn(keyword.location, "Degenerate triangle. Please remove.");
    return triangle;
}

Shape Parser::parsePolygon() {
    const Token keyword = beginShape();
    const int count = parseCount("polygon points");
    if (count < 3) throw SceneError(keyword.location, "Polygon needs at least three points.");
    Polygon polygon;
    for (int i = 0; i < count; ++i) {
        acceptComma();
        polygon.points.push_back(parseVector());
    }
    if (polygon.points.front() != polygon.points.back()) {
        warn(keyword.location, "Polygon not closed. Closing it.");
        polygon.points.push_back(polygon.points.front());
    }
    return polygon;
}

Shape Parser::parseSuperellipsoid() {
    beginShape();
    const glm::dvec2 exponents = parseUvVector();
    return Superellipsoid{exponents.x, exponents.y};
}

Shape Parser::parseQuadric() {
    beginShape();
    Quadric quadric;
    quadric.squares = parseVector();
    acceptComma();
    quadric.mixed = parseVector();
    acceptComma();
    quadric.linear = parseVector();
    acceptComma();
    quadric.constant = parseFloat();
    return quadric;
}

Shape Parser::parseOvus() {
    beginShape();
    Ovus ovus;
    ovus.bottomRadius = parseFloat();
    acceptComma();
    ovus.topRadius = parseFloat();
    return ovus;
}

// ---------------------------------------------------------------------------------------------------
// Polynomials

namespace {

int termCount(int order) { return (order + 1) * (order + 2) * (order + 3) / 6; }

// Where the term x^i y^j z^k sits in POV-Ray's coefficient order: by falling power of x, then of y,
// then of z (x^4, x^3 y, x^3 z, x^3, x^2 y^2, ... for a quartic).
int termIndex(int order, int i, int j, int k) {
    int index = 0;
    // Every power of x above i comes first, with all (j, k) of total at most order - that power.
    for (int a = order; a > i; --a) index += (order - a + 1) * (order - a + 2) / 2;
    // Then, at x^i, every power of y above j, each with its powers of z.
    for (int b = order - i; b > j; --b) index += order - i - b + 1;
    return index + (order - i - j - k);
}

}  // namespace

// cubic { <20 coefficients> }, quartic { <35> }, poly { ORDER, <coefficients> }.
Shape Parser::parsePolynomial() {
    const Token keyword = beginShape();
    Polynomial polynomial;
    if (keyword.is(Keyword::Cubic)) polynomial.order = 3;
    else if (keyword.is(Keyword::Quartic)) polynomial.order = 4;
    else {
        const SourceLocation where = peek().location;
        polynomial.order = int(parseFloat());
        if (polynomial.order < 2 || polynomial.order > 35)
            throw SceneError(where, "Order of poly is out of range.");
        acceptComma();
    }
    // The coefficients are one vector literal, longer than the five components an expression holds.
    const Token open = expect(TokenKind::LeftAngle, "to start the coefficients");
    const int count = termCount(polynomial.order);
    ++insideVector_;
    for (int i = 0; i < count; ++i) {
        polynomial.coefficients.push_back(parseFloat());
        if (i + 1 < count) acceptComma();  // as in any vector, the commas may go
    }
    --insideVector_;
    if (!peek().is(TokenKind::RightAngle))
        throw SceneError(open.location, keyword.text + " needs " + std::to_string(count) + " coefficients");
    take();
    return polynomial;
}

// polynomial { ORDER, xyz(i, j, k): COEFFICIENT, ... }
Shape Parser::parsePolynomialTerms() {
    beginShape();
    Polynomial polynomial;
    const SourceLocation where = peek().location;
    polynomial.order = int(parseFloat());
    if (polynomial.order < 2 || polynomial.order > 35) throw SceneError(where, "Order of poly is out of range.");
    polynomial.coefficients.assign(termCount(polynomial.order), 0.0);
    for (;;) {
        acceptComma();
        if (!peek().is(Keyword::Xyz)) break;
        const Token xyz = take();
        expect(TokenKind::LeftParen, "after 'xyz'");
        const int i = int(parseFloat());
        acceptComma();
        const int j = int(parseFloat());
        acceptComma();
        const int k = int(parseFloat());
        expect(TokenKind::RightParen, "to close xyz(...)");
        expect(TokenKind::Colon, "after xyz(...)");
        const double coefficient = parseFloat();
        if (i < 0 || j < 0 || k < 0 || i + j + k > polynomial.order)
            throw SceneError(xyz.location, "Polynomial term out of range.");
        polynomial.coefficients[termIndex(polynomial.order, i, j, k)] = coefficient;
    }
    return polynomial;
}

// ---------------------------------------------------------------------------------------------------
// Swept and turned outlines

namespace {

bool acceptSpline(OutlineSpline& choice, Keyword keyword) {
    switch (keyword) {
    case Keyword::LinearSpline: choice = OutlineSpline::Linear; return true;
    case Keyword::QuadraticSpline: choice = OutlineSpline::Quadratic; return true;
    case Keyword::CubicSpline: choice = OutlineSpline::Cubic; return true;
    case Keyword::BezierSpline: choice = OutlineSpline::Bezier; return true;
    default: return false;
    }
}

// POV-Ray's walk over a linear, quadratic or cubic prism's points: each loop ends on the point it
// began with (the first, or the second for the splines with a guide point), and the next loop begins
// after the points that close it. Whether the last piece looked at closed a loop, and where the
// last loop began.
struct LoopWalk {
    bool closed = false;
    glm::dvec2 start{0.0};
};

LoopWalk walkLoops(const Prism& prism) {
    const auto& p = prism.points;
    const std::size_t skip = prism.spline == OutlineSpline::Linear ? 1 : prism.spline == OutlineSpline::Quadratic ? 2 : 3;
    std::size_t i = prism.spline == OutlineSpline::Linear ? 1 : 2;
    LoopWalk walk{false, p[i - 1]};
    for (; i < p.size(); ++i) {
        walk.closed = false;
        if (std::abs(walk.start.x - p[i].x) < kEpsilon && std::abs(walk.start.y - p[i].y) < kEpsilon) {
            i += skip;
            if (i < p.size()) walk.start = p[i];
            walk.closed = true;
        }
    }
    return walk;
}

bool samePoint(const glm::dvec2& a, const glm::dvec2& b) {
    return std::abs(a.x - b.x) <= kEpsilon && std::abs(a.y - b.y) <= kEpsilon;
}

// A Bezier outline closes when each run of pieces that follow on from one another ends where it began.
bool bezierCloses(const std::vector<glm::dvec2>& p) {
    if (p.empty()) return true;
    std::size_t loopStart = 0;
    for (std::size_t i = 4; i < p.size(); i += 4) {
        if (samePoint(p[i], p[i - 1])) continue;
        if (!samePoint(p[i - 1], p[loopStart])) return false;
        loopStart = i;
    }
    return samePoint(p.back(), p[loopStart]);
}

bool outlineCloses(const Prism& prism) {
    return prism.spline == OutlineSpline::Bezier ? bezierCloses(prism.points) : walkLoops(prism).closed;
}

glm::dvec2 lastLoopStart(const Prism& prism) { return walkLoops(prism).start; }

}  // namespace

// prism { [SPLINE] [SWEEP] HEIGHT1, HEIGHT2, N, <POINT>... [open] }
Shape Parser::parsePrism() {
    const Token keyword = beginShape();
    Prism prism;
    for (;;) {
        const Token& next = peek();
        if (next.is(TokenKind::Keyword) && acceptSpline(prism.spline, next.keyword)) take();
        else if (accept(Keyword::LinearSweep)) prism.conicSweep = false;
        else if (accept(Keyword::ConicSweep)) prism.conicSweep = true;
        else break;
    }
    prism.height1 = parseFloat();
    acceptComma();
    prism.height2 = parseFloat();
    acceptComma();
    const int count = parseCount("prism points");
    for (int i = 0; i < count; ++i) {
        acceptComma();
        prism.points.push_back(parseUvVector());
    }
    struct Minimum {
        OutlineSpline spline;
        int points;
        const char* message;
    };
    static constexpr Minimum minimums[] = {
        {OutlineSpline::Linear, 3, "Prism with linear splines must have at least three points."},
        {OutlineSpline::Quadratic, 5, "Prism with quadratic splines must have at least five points."},
        {OutlineSpline::Cubic, 6, "Prism with cubic splines must have at least six points."},
    };
    for (const Minimum& minimum : minimums) {
        if (prism.spline == minimum.spline && count < minimum.points) throw SceneError(keyword.location, minimum.message);
    }
    if (prism.spline == OutlineSpline::Bezier && count % 4 != 0)
        throw SceneError(keyword.location, "Prism with Bezier splines must have four points per segment.");
    if (prism.height1 > prism.height2) std::swap(prism.height1, prism.height2);
    prism.open = accept(Keyword::Open);
    if (!outlineCloses(prism)) {
        if (prism.spline == OutlineSpline::Linear) {
            warn(keyword.location, "Linear prism not closed. Closing it.");
            prism.points.push_back(lastLoopStart(prism));
        } else {
            warn(keyword.location, "Prism not closed. Ignoring it.");
            prism.unclosed = true;
        }
    }
    PrismOutline outline(prism);
    for (SplineSegment segment; outline.next(segment);) {}
    if (outline.ranOut()) throw SceneError(keyword.location, "Too few points in prism.");
    return prism;
}

// lathe { [SPLINE] N, <POINT>... }
Shape Parser::parseLathe() {
    const Token keyword = beginShape();
    Lathe lathe;
    while (peek().is(TokenKind::Keyword) && acceptSpline(lathe.spline, peek().keyword)) take();
    const int count = parseCount("lathe points");
    for (int i = 0; i < count; ++i) {
        acceptComma();
        lathe.points.push_back(parseUvVector());
    }
    struct Minimum {
        OutlineSpline spline;
        int points;
        const char* message;
    };
    // POV-Ray 3.7's message for cubic lathes does say "Prism".
    static constexpr Minimum minimums[] = {
        {OutlineSpline::Linear, 2, "Lathe with linear splines must have at least two points."},
        {OutlineSpline::Quadratic, 3, "Lathe with quadratic splines must have at least three points."},
        {OutlineSpline::Cubic, 4, "Prism with cubic splines must have at least four points."},
    };
    for (const Minimum& minimum : minimums) {
        if (lathe.spline == minimum.spline && count < minimum.points) throw SceneError(keyword.location, minimum.message);
    }
    if (lathe.spline == OutlineSpline::Bezier && count % 4 != 0)
        throw SceneError(keyword.location, "Lathe with Bezier splines must have four points per segment.");
    return lathe;
}

// sor { N, <POINT>... [open] }
Shape Parser::parseSor() {
    const Token keyword = beginShape();
    Sor sor;
    const int count = parseCount("sor points");
    for (int i = 0; i < count; ++i) {
        acceptComma();
        sor.points.push_back(parseUvVector());
    }
    if (count < 4) throw SceneError(keyword.location, "Surface of revolution must have at least four points.");
    // The heights between the two guide points must rise.
    for (int i = 1; i + 2 < count; ++i) {
        if (sor.points[i].y >= sor.points[i + 1].y)
            throw SceneError(keyword.location, "Incorrect point in surface of revolution.");
    }
    sor.open = accept(Keyword::Open);
    return sor;
}

// sphere_sweep { linear_spline | b_spline | cubic_spline  N, <CENTER>, RADIUS ... [tolerance T] }
Shape Parser::parseSphereSweep() {
    const Token keyword = beginShape();
    SphereSweep sweep;
    const Token kind = take();
    int minimum = 2;
    if (kind.is(Keyword::LinearSpline)) sweep.kind = SweepKind::Linear;
    else if (kind.is(Keyword::BSpline)) sweep.kind = SweepKind::BSpline, minimum = 4;
    else if (kind.is(Keyword::CubicSpline)) sweep.kind = SweepKind::CubicSpline, minimum = 4;
    else unexpected(kind, "linear_spline, b_spline or cubic_spline");
    const int count = parseCount("spheres");
    if (count < minimum) throw SceneError(keyword.location, "Too few modeling spheres for interpolation type.");
    for (int i = 0; i < count; ++i) {
        acceptComma();
        SphereSweep::Sphere sphere;
        sphere.center = parseVector();
        acceptComma();
        sphere.radius = parseFloat();
        sweep.spheres.push_back(sphere);
    }
    if (accept(Keyword::Tolerance)) sweep.tolerance = parseFloat();
    return sweep;
}

// bicubic_patch { [type T] [flatness F] [u_steps U] [v_steps V] [accuracy A] [uv_vectors UV1 UV2 UV3 UV4]
//                 16 POINTS }
Shape Parser::parseBicubicPatch() {
    const Token keyword = beginShape();
    BicubicPatch patch;
    for (;;) {
        if (accept(Keyword::Type)) patch.type = int(parseFloat());
        else if (accept(Keyword::Flatness)) patch.flatness = parseFloat();
        else if (accept(Keyword::USteps)) patch.uSteps = int(parseFloat());
        else if (accept(Keyword::VSteps)) patch.vSteps = int(parseFloat());
        else if (accept(Keyword::Accuracy)) patch.accuracy = parseFloat();
        else if (accept(Keyword::UvVectors)) {
            for (glm::dvec2& corner : patch.uvCorners) {
                corner = parseUvVector();
                acceptComma();
            }
        } else break;
        acceptComma();
    }
    // The old form gives type, flatness, u_steps and v_steps as four bare numbers.
    const Token& next = peek();
    if (next.is(TokenKind::Number) || next.is(TokenKind::Minus) || next.is(TokenKind::Plus) || next.is(TokenKind::LeftParen)) {
        warn(next.location, "Should use keywords for bicubic parameters.");
        patch.type = int(parseFloat());
        acceptComma();
        patch.flatness = parseFloat();
        acceptComma();
        patch.uSteps = int(parseFloat());
        acceptComma();
        patch.vSteps = int(parseFloat());
        acceptComma();
    }
    if (patch.type != 0 && patch.type != 1) throw SceneError(keyword.location, "Patch type must be 0 or 1.");
    for (int i = 0; i < 16; ++i) {
        patch.points[i] = parseVector();
        if (i < 15) acceptComma();
    }
    return patch;
}

// ---------------------------------------------------------------------------------------------------
// Blob

// blob { [threshold T] COMPONENT... [sturm] [hierarchy] } where COMPONENT is
// sphere { <C>, R, [strength] S [MODIFIERS] }, cylinder { <A>, <B>, R, [strength] S [MODIFIERS] } or
// the old `component S, R, <C>`.
Shape Parser::parseBlob() {
    const Token keyword = beginShape();
    Blob blob;
    for (;;) {
        if (accept(Keyword::Threshold)) {
            blob.threshold = parseFloat();
            continue;
        }
        if (accept(Keyword::Component)) {
            BlobComponent component;
            component.strength = parseFloat();
            acceptComma();
            component.radius = parseFloat();
            acceptComma();
            component.center = parseVector();
            blob.components.push_back(component);
            continue;
        }
        const bool sphere = peek().is(Keyword::Sphere);
        if (!sphere && !peek().is(Keyword::Cylinder)) break;
        blob.components.push_back(parseBlobComponent(sphere));
    }
    if (blob.components.empty()) throw SceneError(keyword.location, "Need at least one component in a blob.");
    blob.field = std::make_shared<const BlobField>(blobField(blob));
    return blob;
}

BlobComponent Parser::parseBlobComponent(bool sphere) {
    beginShape();
    BlobComponent component;
    component.texture = defaultTexture_;
    component.kind = sphere ? BlobComponent::Kind::Sphere : BlobComponent::Kind::Cylinder;
    component.center = parseVector();
    acceptComma();
    if (!sphere) {
        component.end = parseVector();
        acceptComma();
    }
    component.radius = parseFloat();
    acceptComma();
    accept(Keyword::Strength);
    component.strength = parseFloat();
    for (;;) {
        if (parseTransformItem(component.transform)) continue;
        const Token& token = peek();
        if (token.is(Keyword::Pigment)) parsePigment(component.texture.edit().pigment);
        else if (token.is(Keyword::Finish)) parseFinish(component.texture.edit().finish);
        else if (token.is(Keyword::Texture)) parseTexture(component.texture.edit());
        else if (token.is(Keyword::Normal)) skipBlock(take());
        else if (accept(TokenKind::RightBrace)) break;
        else reject(take(), "a blob component modifier or '}'");
        component.hasTexture = true;
    }
    return component;
}

// ---------------------------------------------------------------------------------------------------
// Height field

// height_field { TYPE "FILE" | "FILE" | function W, H { FUNCTION } [gamma G] [premultiplied B] [smooth]
// [water_level W] }
Shape Parser::parseHeightField() {
    beginShape();
    HeightField field;
    static const std::map<Keyword, const char*> formats = {
        {Keyword::Gif, "gif"}, {Keyword::Tga, "tga"}, {Keyword::Pot, "pot"}, {Keyword::Png, "png"},
        {Keyword::Pgm, "pgm"}, {Keyword::Ppm, "ppm"}, {Keyword::Jpeg, "jpeg"}, {Keyword::Tiff, "tiff"},
        {Keyword::Exr, "exr"}, {Keyword::Hdr, "hdr"}, {Keyword::Sys, "sys"}, {Keyword::Iff, "iff"},
        {Keyword::Bmp, "bmp"},
    };
    const Token& first = peek();
    if (first.is(Keyword::Function)) {
        field.format = "function";
        const Token keyword = take();
        field.grid = sampleHeightGrid(keyword, field.functionColumns, field.functionRows);
    } else {
        if (first.is(TokenKind::Keyword) && formats.count(first.keyword)) field.format = formats.at(take().keyword);
        const Token nameToken = peek();
        const std::string name = parseString();
        if (field.format.empty()) {
            // The extension names the format: "x.PNG" is a png.
            field.format = std::filesystem::path(name).extension().string();
            if (!field.format.empty()) field.format.erase(0, 1);
            std::transform(field.format.begin(), field.format.end(), field.format.begin(),
                           [](unsigned char c) { return char(std::tolower(c)); });
        }
        field.file = findImageFile(name, field.format, nameToken.location).string();
        field.grid = loadHeightGrid(field.file, field.format, nameToken.location);
    }
    for (;;) {
        if (accept(Keyword::Smooth)) field.smooth = true;
        else if (accept(Keyword::WaterLevel)) field.waterLevel = parseFloat();
        else if (accept(Keyword::Gamma)) parseFloat();  // heights are data: POV-Ray 3.7 ignores it here
        else if (accept(Keyword::Premultiplied)) parseOptionalSwitch();
        else break;
    }
    return field;
}

std::filesystem::path Parser::findImageFile(const std::string& name, const std::string& format, SourceLocation where) {
    std::error_code ignored;
    // As POV-Ray: the name as written, else with the format's extension appended.
    for (const std::string& candidate : {name, name + "." + format}) {
        const auto path = tokens_.resolve(candidate);
        if (!path.empty() && std::filesystem::is_regular_file(path, ignored)) return path;
    }
    throw SceneError(where, "Cannot find file '" + name + "', even after trying to append file type extension.");
}

std::shared_ptr<const HeightGrid> Parser::loadHeightGrid(const std::string& file, const std::string& format,
                                                         SourceLocation where) {
    Image image;
    try {
        image = readImage(file);
    } catch (const std::exception& error) {
        // Not a parse error: the shape stays in the scene, without heights, and is reported.
        warn(where, "cannot read height_field image '" + file + "': " + error.what());
        return nullptr;
    }
    return std::make_shared<HeightGrid>(heightGridOfImage(image, format, paletteOf(file)));
}

std::shared_ptr<const HeightGrid> Parser::sampleHeightGrid(const Token& keyword, int& columns, int& rows) {
    // As POV-Ray, the resolution rounds to the nearest whole number.
    columns = int(parseFloat() + 0.5);
    acceptComma();
    rows = int(parseFloat() + 0.5);
    if (columns < 2 || rows < 2) throw SceneError(keyword.location, "a function height_field needs at least 2 x 2 points");
    if (!peek().is(TokenKind::LeftBrace)) unexpected(peek(), "'{' after the function height_field's resolution");
    tokens_.unget(Token(keyword));
    const Value value = parseFunctionDeclaration();
    const auto& thing = value.thing()->thing;
    const auto* function = std::get_if<std::shared_ptr<const Function>>(&thing);
    const auto* vector = std::get_if<std::shared_ptr<const VectorFunction>>(&thing);
    // POV-Ray takes a float function or a colour (five-valued) one.
    if (vector && (*vector)->resultSize() != 5) vector = nullptr;
    if (!function && !vector) throw SceneError(keyword.location, "Unsupported function type in function image.");
    const bool supported = function ? (*function)->supported() : (*vector)->supported();
    if (!supported) {
        // As an unreadable image: the shape stays, without heights, and is reported.
        warn(keyword.location, "height_field function built on a pattern or pigment that functions cannot evaluate yet");
        return nullptr;
    }
    return std::make_shared<HeightGrid>(heightGridOfFunction(function ? function->get() : nullptr,
                                                             vector ? vector->get() : nullptr, columns, rows,
                                                             functionContext()));
}

// ---------------------------------------------------------------------------------------------------
// Text

// text { ttf "FONT" "STRING" THICKNESS, OFFSET }
Shape Parser::parseText() {
    const Token keyword = beginShape();
    Text text;
    const Token kind = take();
    const Token fontToken = peek();
    if (kind.is(Keyword::Ttf)) {
        text.font = parseString();
    } else if (kind.is(Keyword::Internal)) {
        // `internal N`: POV-Ray 3.7's built-in fonts, copies of these files of its include folder;
        // a number out of range means the first.
        static constexpr const char* builtIn[] = {"povlogo.ttf", "timrom.ttf", "cyrvetic.ttf", "crystal.ttf"};
        const int number = int(parseFloat());
        text.font = builtIn[number >= 0 && number < int(std::size(builtIn)) ? number : 0];
    } else {
        unexpected(kind, "'ttf' or 'internal'");
    }
    acceptComma();
    // As POV-Ray: the name as written, else with ".ttf" appended. POV-Ray stops at a font it cannot
    // find; povtrace keeps the text (without glyphs) and warns, so that the rest of the scene renders.
    std::error_code ignored;
    for (const std::string& candidate : {text.font, text.font + ".ttf"}) {
        const auto path = tokens_.resolve(candidate);
        if (!path.empty() && std::filesystem::is_regular_file(path, ignored)) {
            text.fontPath = path.string();
            break;
        }
    }
    if (text.fontPath.empty())
        warn(fontToken.location, "Cannot find file '" + text.font + "', even after trying to append file type extension.");
    text.text = decodeUtf8(parseString());
    acceptComma();
    text.thickness = parseFloat();
    acceptComma();
    const Value offset = parseExpression();
    if (!offset.isNumeric()) throw SceneError(keyword.location, "expected the text's offset");
    text.offset = offset.isFloat() ? glm::dvec3(offset.number()) : offset.asVector(3).xyz();
    if (!text.fontPath.empty()) {
        try {
            text.layout = layoutText(text, utf8Charset_ ? FontCharset::Utf8 : FontCharset::Ascii);
        } catch (const FontError& error) {
            throw SceneError(fontToken.location, "cannot read TrueType font '" + text.fontPath + "': " + error.what());
        }
    }
    return text;
}

// ---------------------------------------------------------------------------------------------------
// Meshes

// mesh { TRIANGLE... [inside_vector V] } with triangle { A, B, C [uv_vectors ...] [texture] } and
// smooth_triangle { A, NA, B, NB, C, NC [uv_vectors ...] [texture] }.
Shape Parser::parseMesh() {
    const Token keyword = beginShape();
    auto data = std::make_shared<MeshData>();
    for (;;) {
        const bool smooth = peek().is(Keyword::SmoothTriangle);
        if (!smooth && !peek().is(Keyword::Triangle)) break;
        parseMeshTriangle(*data, smooth);
    }
    if (data->triangles.empty()) throw SceneError(keyword.location, "No triangles in triangle mesh.");
    data->triangleTree = buildTriangleTree(*data);
    Mesh mesh;
    mesh.data = std::move(data);
    if (accept(Keyword::InsideVector)) mesh.insideVector = parseVector();
    return mesh;
}

void Parser::parseMeshTriangle(MeshData& data, bool smooth) {
    beginShape();
    std::array<glm::dvec3, 3> corners{}, normals{};
    for (int i = 0; i < 3; ++i) {
        corners[i] = parseVector();
        acceptComma();
        if (smooth) {
            normals[i] = parseVector();
            acceptComma();
        }
    }
    MeshTriangle triangle;
    for (int i = 0; i < 3; ++i) {
        triangle.vertices[i] = int(data.vertices.size());
        data.vertices.push_back(corners[i]);
        if (smooth) {
            triangle.normals[i] = int(data.normals.size());
            data.normals.push_back(unitCornerNormal(normals[i]));
        }
    }
    if (accept(Keyword::UvVectors)) {
        for (int i = 0; i < 3; ++i) {
            triangle.uvs[i] = int(data.uvs.size());
            data.uvs.push_back(parseUvVector());
            if (i < 2) acceptComma();
        }
    }
    auto addTexture = [&](int slot) {
        Texture texture = *defaultTexture_;
        parseTexture(texture);
        triangle.textures[slot] = int(data.textures.size());
        data.textures.push_back(texture);
    };
    if (peek().is(Keyword::Texture)) {
        addTexture(0);
    } else if (peek().is(Keyword::TextureList)) {
        take();
        expect(TokenKind::LeftBrace, "after 'texture_list'");
        for (int i = 0; i < 3; ++i) addTexture(i);
        expect(TokenKind::RightBrace, "to close the texture_list");
    }
    expect(TokenKind::RightBrace, "to close the mesh triangle");
    // As POV-Ray, a mesh leaves out its degenerate triangles without a word.
    if (degenerateTriangle(corners[0], corners[1], corners[2])) return;
    data.triangles.push_back(triangle);
}

namespace {

template <typename T>
void checkIndex(int index, const std::vector<T>& table, SourceLocation where, const char* message) {
    if (index < 0 || std::size_t(index) >= table.size()) throw SceneError(where, message);
}

}  // namespace

// mesh2 { vertex_vectors { N, <V>... } [normal_vectors { N, <V>... }] [uv_vectors { N, <UV>... }]
//         [texture_list { N, texture {...}... }] face_indices { N, <A,B,C> [, T [, T2, T3]]... }
//         [normal_indices { N, <A,B,C>... }] [uv_indices { N, <A,B,C>... }] [inside_vector V] }
Shape Parser::parseMesh2() {
    const Token keyword = beginShape();
    auto data = std::make_shared<MeshData>();
    // Reads `listKeyword { count, item, item ... }`; reserve(count) first, so that the lists of a
    // mesh of 10^6 triangles take only the memory they fill. A count past a few million reserves no
    // more than that: a mistyped count must not take the machine's memory before the list's end
    // shows it wrong.
    auto readList = [&](Keyword listKeyword, auto reserve, auto readItem) -> bool {
        if (!peek().is(listKeyword)) return false;
        const Token list = take();
        expect(TokenKind::LeftBrace, ("after '" + list.text + "'").c_str());
        const int count = parseCount("items");
        constexpr int kMostReserved = 1 << 22;
        reserve(std::size_t(std::clamp(count, 0, kMostReserved)));
        for (int i = 0; i < count; ++i) {
            acceptComma();
            readItem(i);
        }
        acceptComma();
        expect(TokenKind::RightBrace, ("to close the " + list.text).c_str());
        return true;
    };
    auto readTriple = [&]() {
        const glm::dvec3 v = parseVector();
        return std::array<int, 3>{int(v.x), int(v.y), int(v.z)};
    };
    const auto reserveIn = [](auto& list) { return [&list](std::size_t count) { list.reserve(count); }; };
    const auto reserveNothing = [](std::size_t) {};
    if (!readList(Keyword::VertexVectors, reserveIn(data->vertices), [&](int) { data->vertices.push_back(parseVector()); }))
        unexpected(peek(), "'vertex_vectors'");
    bool warnedZeroNormal = false;
    readList(Keyword::NormalVectors, reserveIn(data->normals), [&](int) {
        const Token at = peek();
        glm::dvec3 n = parseVector();
        if (std::abs(n.x) < kZeroNormal && std::abs(n.y) < kZeroNormal && std::abs(n.z) < kZeroNormal) {
            if (!warnedZeroNormal) warn(at.location, "Normal vector in mesh2 cannot be zero - changing it to <1,0,0>.");
            warnedZeroNormal = true;
            n.x = 1.0;
        }
        data->normals.push_back(unitCornerNormal(n));
    });
    readList(Keyword::UvVectors, reserveIn(data->uvs), [&](int) { data->uvs.push_back(parseUvVector()); });
    readList(Keyword::TextureList, reserveIn(data->textures), [&](int) {
        Texture texture = *defaultTexture_;
        parseTexture(texture);
        data->textures.push_back(texture);
    });
    // The faces go straight into the mesh's list; where each was written is kept beside it for the
    // index checks, which wait for normal_indices and uv_indices.
    std::vector<MeshTriangle>& faces = data->triangles;
    std::vector<SourceLocation> faceLocations;
    const auto reserveFaces = [&](std::size_t count) {
        faces.reserve(count);
        faceLocations.reserve(count);
    };
    const bool haveFaces = readList(Keyword::FaceIndices, reserveFaces, [&](int) {
        const SourceLocation where = peek().location;
        MeshTriangle triangle;
        triangle.vertices = readTriple();
        for (int corner = 0; corner < 3; ++corner) {
            if (corner > 0 && triangle.textures[0] < 0) break;
            if (!peekOperator().is(TokenKind::Comma)) break;
            takeRaw();
            if (!nextIsFloat()) break;  // a vector identifier starts the next face
            triangle.textures[corner] = int(parseFloat());
            if (corner == 0 && !peekOperator().is(TokenKind::Comma)) break;
        }
        faces.push_back(triangle);
        faceLocations.push_back(where);
    });
    if (!haveFaces) unexpected(peek(), "'face_indices'");
    std::size_t normalFace = 0, uvFace = 0;
    const bool haveNormals = readList(Keyword::NormalIndices, reserveNothing, [&](int) {
        const auto triple = readTriple();
        if (normalFace < faces.size()) faces[normalFace++].normals = triple;
    });
    const bool haveUvs = readList(Keyword::UvIndices, reserveNothing, [&](int) {
        const auto triple = readTriple();
        if (uvFace < faces.size()) faces[uvFace++].uvs = triple;
    });
    Mesh mesh;
    mesh.fromMesh2 = true;
    if (accept(Keyword::InsideVector)) mesh.insideVector = parseVector();
    // Checked in order, and the degenerate ones dropped, in place.
    std::size_t kept = 0;
    for (std::size_t face = 0; face < faces.size(); ++face) {
        MeshTriangle triangle = faces[face];
        const SourceLocation& where = faceLocations[face];
        // Without normal_indices (uv_indices), the face indices index the normals (uvs) too.
        if (!haveNormals && !data->normals.empty()) triangle.normals = triangle.vertices;
        if (!haveUvs && !data->uvs.empty()) triangle.uvs = triangle.vertices;
        for (int corner = 0; corner < 3; ++corner) {
            checkIndex(triangle.vertices[corner], data->vertices, where, "Mesh face index out of range.");
            if (triangle.normals[corner] >= 0)
                checkIndex(triangle.normals[corner], data->normals, where, "Mesh normal index out of range.");
            if (triangle.uvs[corner] >= 0) checkIndex(triangle.uvs[corner], data->uvs, where, "Mesh uv index out of range.");
            if (triangle.textures[corner] >= 0)
                checkIndex(triangle.textures[corner], data->textures, where, "Texture index out of range in mesh2.");
        }
        const auto& v = triangle.vertices;
        if (degenerateTriangle(data->vertices[v[0]], data->vertices[v[1]], data->vertices[v[2]])) continue;
        faces[kept++] = triangle;
    }
    faces.resize(kept);
    faceLocations = {};
    if (data->triangles.empty()) throw SceneError(keyword.location, "No triangles in triangle mesh.");
    data->triangleTree = buildTriangleTree(*data);
    mesh.data = std::move(data);
    return mesh;
}

// ---------------------------------------------------------------------------------------------------
// Shapes defined by functions.

// contained_by { box { A, B } } or contained_by { sphere { C, R } }
Container Parser::parseContainer() {
    take();
    expect(TokenKind::LeftBrace, "after 'contained_by'");
    Container container;
    const Token kind = take();
    expect(TokenKind::LeftBrace, "after the container's shape");
    if (kind.is(Keyword::Box)) {
        container.corner1 = parseVector();
        acceptComma();
        container.corner2 = parseVector();
    } else if (kind.is(Keyword::Sphere)) {
        container.sphere = true;
        container.center = parseVector();
        acceptComma();
        container.radius = parseFloat();
    } else {
        unexpected(kind, "'box' or 'sphere'");
    }
    expect(TokenKind::RightBrace, "to close the container's shape");
    expect(TokenKind::RightBrace, "to close contained_by");
    return container;
}

// isosurface { function { ... } [contained_by { ... }] [threshold F] [accuracy F] [max_gradient F]
//              [evaluate P0, P1, P2] [open] [max_trace N | all_intersections] }
Shape Parser::parseIsosurface() {
    beginShape();
    Isosurface iso;
    const SourceLocation where = peek().location;
    if (!peek().is(Keyword::Function)) unexpected(peek(), "'function'");
    iso.function = parseFloatFunction();
    // POV-Ray's limit on the crossings one ray looks for.
    constexpr int kMostTraces = 10;
    for (;;) {
        const Token& token = peek();
        if (token.is(Keyword::ContainedBy)) iso.containedBy = parseContainer();
        else if (accept(Keyword::Threshold)) iso.threshold = parseFloat();
        else if (accept(Keyword::Accuracy)) iso.accuracy = parseFloat();
        else if (accept(Keyword::MaxGradient)) iso.maxGradient = parseFloat();
        else if (accept(Keyword::Evaluate)) {
            glm::dvec3 e;
            e.x = parseFloat();
            acceptComma();
            e.y = parseFloat();
            acceptComma();
            e.z = parseFloat();
            iso.evaluate = e;
        } else if (accept(Keyword::Open)) iso.open = true;
        else if (accept(Keyword::MaxTrace)) iso.maxTrace = int(parseFloat());
        else if (accept(Keyword::AllIntersections)) iso.maxTrace = kMostTraces;
        else break;
    }
    // POV-Ray's repairs, with its warnings.
    if (iso.accuracy <= 0) {
        warn(where, "Isosurface 'accuracy' is not positive. Using 0.001 (default).");
        iso.accuracy = 0.001;
    }
    if (iso.maxGradient <= 0) {
        warn(where, "Isosurface 'max_gradient' is not positive. Using 1.1 (default).");
        iso.maxGradient = 1.1;
    }
    if (iso.maxTrace > kMostTraces) {
        warn(where, "Isosurface 'max_trace' exceeds maximum of 10. Using maximum.");
        iso.maxTrace = kMostTraces;
    }
    if (iso.maxTrace < 1) {
        warn(where, "Isosurface 'max_trace' is not positive. Using 1 (default).");
        iso.maxTrace = 1;
    }
    // The box's corners in order: the intersection takes corner1 as the low one.
    if (!iso.containedBy.sphere) {
        const glm::dvec3 low = glm::min(iso.containedBy.corner1, iso.containedBy.corner2);
        iso.containedBy.corner2 = glm::max(iso.containedBy.corner1, iso.containedBy.corner2);
        iso.containedBy.corner1 = low;
    }
    if (iso.evaluate) {
        iso.adaptedGradient = std::make_shared<AdaptedGradient>();
        iso.adaptedGradient->value = iso.maxGradient;
    }
    // trace() during parsing sees the settings so far; run() puts in the final ones.
    *shapeFunctionContext_ = functionContext();
    iso.context = shapeFunctionContext_;
    return iso;
}

// parametric { function { X } function { Y } function { Z } <U1, V1>, <U2, V2> [contained_by { ... }]
//              [max_gradient F] [accuracy F] [precompute DEPTH, x, y, z] }
Shape Parser::parseParametric() {
    beginShape();
    Parametric parametric;
    for (auto& function : parametric.functions) {
        if (!peek().is(Keyword::Function)) unexpected(peek(), "'function'");
        function = parseFloatFunction();
        acceptComma();
    }
    parametric.uvMin = parseUvVector();
    acceptComma();
    parametric.uvMax = parseUvVector();
    SourceLocation precomputeAt;
    for (;;) {
        const Token& token = peek();
        if (token.is(Keyword::ContainedBy)) parametric.containedBy = parseContainer();
        else if (accept(Keyword::MaxGradient)) parametric.maxGradient = parseFloat();
        else if (accept(Keyword::Accuracy)) parametric.accuracy = parseFloat();
        else if (accept(Keyword::Precompute)) {
            precomputeAt = peek().location;
            parametric.precomputeDepth = int(parseFloat());
            for (;;) {
                acceptComma();
                if (accept(Keyword::X)) parametric.precomputeX = true;
                else if (accept(Keyword::Y)) parametric.precomputeY = true;
                else if (accept(Keyword::Z)) parametric.precomputeZ = true;
                else break;
            }
            // POV-Ray's limits: the table has 2^depth entries per function.
            if (parametric.precomputeDepth < 1 || parametric.precomputeDepth > 20)
                throw SceneError(precomputeAt, "Precompute: invalid depth");
        } else break;
    }
    // The box's corners in order, as for the isosurface.
    if (!parametric.containedBy.sphere) {
        const glm::dvec3 low = glm::min(parametric.containedBy.corner1, parametric.containedBy.corner2);
        parametric.containedBy.corner2 = glm::max(parametric.containedBy.corner1, parametric.containedBy.corner2);
        parametric.containedBy.corner1 = low;
    }
    *shapeFunctionContext_ = functionContext();
    parametric.context = shapeFunctionContext_;
    // Tabulated with the settings as they stand at the end of the shape's own block.
    parametric.table = tabulateParametric(parametric, *parametric.context);
    return parametric;
}

// julia_fractal { <P> [quaternion | hypercomplex] [FUNCTION] [max_iteration N] [precision F]
//                 [slice <NORMAL>, DISTANCE] }
Shape Parser::parseJuliaFractal() {
    beginShape();
    const SourceLocation shapeStart = peek().location;
    JuliaFractal julia;
    {
        const SourceLocation where = peek().location;
        const Value v = parseExpression();
        if (!v.isNumeric()) throw SceneError(where, "expected the julia parameter, a 4-d vector");
        const VectorValue p = v.asVector(4);
        julia.parameter = {p[0], p[1], p[2], p[3]};
    }
    static const std::map<Keyword, JuliaFunction> functions = {
        {Keyword::Sqr, JuliaFunction::Sqr}, {Keyword::Cube, JuliaFunction::Cube}, {Keyword::Exp, JuliaFunction::Exp},
        {Keyword::Reciprocal, JuliaFunction::Reciprocal}, {Keyword::Sin, JuliaFunction::Sin},
        {Keyword::Asin, JuliaFunction::Asin}, {Keyword::Sinh, JuliaFunction::Sinh}, {Keyword::Asinh, JuliaFunction::Asinh},
        {Keyword::Cos, JuliaFunction::Cos}, {Keyword::Acos, JuliaFunction::Acos}, {Keyword::Cosh, JuliaFunction::Cosh},
        {Keyword::Acosh, JuliaFunction::Acosh}, {Keyword::Tan, JuliaFunction::Tan}, {Keyword::Atan, JuliaFunction::Atan},
        {Keyword::Tanh, JuliaFunction::Tanh}, {Keyword::Atanh, JuliaFunction::Atanh}, {Keyword::Ln, JuliaFunction::Ln},
    };
    for (;;) {
        const Token& token = peek();
        if (accept(Keyword::Quaternion)) julia.algebra = JuliaAlgebra::Quaternion;
        else if (accept(Keyword::Hypercomplex)) julia.algebra = JuliaAlgebra::Hypercomplex;
        else if (token.is(TokenKind::Keyword) && functions.count(token.keyword)) julia.function = functions.at(take().keyword);
        else if (accept(Keyword::Pwr)) {
            julia.function = JuliaFunction::Pwr;
            julia.exponent = parseUvVector();
        } else if (accept(Keyword::MaxIteration)) julia.maxIteration = std::max(1, int(std::floor(parseFloat())));
        // Below 1 the march's least step, 1/precision, would exceed a unit: POV-Ray holds it at 1.
        else if (accept(Keyword::Precision)) julia.precision = std::max(1.0, parseFloat());
        else if (accept(Keyword::Slice)) {
            const SourceLocation where = peek().location;
            const Value v = parseExpression();
            if (!v.isNumeric()) throw SceneError(where, "expected the slice's normal, a 4-d vector");
            const VectorValue n = v.asVector(4);
            julia.sliceNormal = {n[0], n[1], n[2], n[3]};
            acceptComma();
            julia.sliceDistance = parseFloat();
            // POV-Ray makes the normal unit length but leaves the distance as written.
            const double length = glm::length(julia.sliceNormal);
            if (length < 1e-10) throw SceneError(where, "the slice's normal is zero");
            if (std::abs(julia.sliceNormal.w) < 1e-10) throw SceneError(where, "the slice's normal has no t component");
            julia.sliceNormal /= length;
        } else break;
    }
    if (julia.algebra == JuliaAlgebra::Quaternion && julia.function != JuliaFunction::Sqr &&
        julia.function != JuliaFunction::Cube)
        throw SceneError(shapeStart, "a quaternion julia_fractal supports only sqr and cube");
    return julia;
}

}  // namespace povtrace
