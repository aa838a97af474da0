// text: the TrueType reader on POV-Ray's timrom.ttf (values read from the file's tables by hand, and
// bounding boxes as POV-Ray 3.7 prints them), the layout with kerning, and hits, misses, normals and
// inside tests on the letter I and on a glyph with a quadratic arc.

#include "geometry/text.h"

#include "geometry/bounds.h"
#include "geometry/intersect.h"
#include "tests/shape_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace povtrace {
namespace {

const std::string kTimesRoman = "/usr/share/povray-3.7/include/timrom.ttf";

#define REQUIRE_FONTS()                                                                       \
    if (!std::filesystem::exists(kTimesRoman)) GTEST_SKIP() << kTimesRoman << " is not installed"

Text timesRoman(const std::u32string& string, double thickness, glm::dvec3 offset = glm::dvec3(0.0)) {
    Text text;
    text.font = "timrom.ttf";
    text.fontPath = kTimesRoman;
    text.text = string;
    text.thickness = thickness;
    text.offset = offset;
    text.layout = layoutText(text);
    return text;
}

glm::dvec3 unit(const glm::dvec3& v) { return v / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

void expectVec(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = 1e-9) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// ---- The reader

TEST(TrueTypeFont, ReadsTimesRomansTables) {
    REQUIRE_FONTS();
    const auto font = TrueTypeFont::load(kTimesRoman);
    EXPECT_EQ(font->unitsPerEm(), 1000);
    EXPECT_EQ(font->glyphCount(), 144);
    // 'A' (the Macintosh cmap comes first for charset ascii): glyph 34, two contours of 28 and 3
    // points, each stored with its first point again at the end.
    const Glyph& a = font->glyph(U'A');
    EXPECT_EQ(a.index, 34);
    EXPECT_EQ(a.metricsIndex, 34);
    ASSERT_EQ(a.contours.size(), 2u);
    EXPECT_EQ(a.contours[0].points.size(), 29u);
    EXPECT_EQ(a.contours[1].points.size(), 4u);
    EXPECT_EQ(a.contours[0].points.back(), a.contours[0].points.front());
    // glyf records the box (6, 0) to (736, 696), but a point lies at x = 742: the box takes it in.
    EXPECT_EQ(a.xMin, 6);
    EXPECT_EQ(a.yMin, 0);
    EXPECT_EQ(a.xMax, 742);
    EXPECT_EQ(a.yMax, 696);
    EXPECT_EQ(font->metric(34).advanceWidth, 750);
    EXPECT_EQ(font->metric(34).leftSideBearing, 6);
    // The letter I: its first point (119, 108) font units, on the curve.
    const Glyph& i = font->glyph(U'I');
    ASSERT_EQ(i.contours.size(), 1u);
    EXPECT_EQ(i.contours[0].points.size(), 21u);
    EXPECT_EQ(i.contours[0].points[0], glm::dvec2(0.119, 0.108));
    EXPECT_TRUE(i.contours[0].onCurve[0]);
    EXPECT_FALSE(i.contours[0].onCurve[2]);  // (119, 627) pulls the serif's arc
}

TEST(TrueTypeFont, KernsPairsOfGlyphs) {
    REQUIRE_FONTS();
    const auto font = TrueTypeFont::load(kTimesRoman);
    EXPECT_EQ(font->kerning(34, 55), glm::ivec2(-187, 0));  // A then V
    EXPECT_EQ(font->kerning(55, 34), glm::ivec2(-150, 0));  // V then A
    EXPECT_EQ(font->kerning(34, 34), glm::ivec2(0, 0));
}

TEST(TrueTypeFont, TheSpaceHasNoOutline) {
    REQUIRE_FONTS();
    // Its glyph (1) is empty; POV-Ray would otherwise read the glyph stored after it.
    const Glyph& space = TrueTypeFont::load(kTimesRoman)->glyph(U' ');
    EXPECT_EQ(space.index, 1);
    EXPECT_TRUE(space.contours.empty());
    EXPECT_EQ(space.xMin, 0);
    EXPECT_EQ(space.xMax, 0);
}

TEST(TrueTypeFont, IsReadOncePerPath) {
    REQUIRE_FONTS();
    EXPECT_EQ(TrueTypeFont::load(kTimesRoman), TrueTypeFont::load(kTimesRoman));
}

TEST(TrueTypeFont, ABadFileIsAnError) {
    EXPECT_THROW(TrueTypeFont(std::vector<std::uint8_t>(40, 0x41), FontCharset::Ascii), FontError);
    EXPECT_THROW(TrueTypeFont(std::vector<std::uint8_t>{0, 1, 0}, FontCharset::Ascii), FontError);
    EXPECT_THROW(TrueTypeFont::load("/no/such/font.ttf"), FontError);
    // A real font cut short: the tables it points at are not there.
    REQUIRE_FONTS();
    std::ifstream in(kTimesRoman, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes.resize(600);
    EXPECT_THROW(TrueTypeFont(bytes, FontCharset::Ascii), FontError);
}

// ---- Layout and bounds

TEST(Text, LaysGlyphsOutWithKerningAndOffset) {
    REQUIRE_FONTS();
    // A: moved left by its box's edge (6 units). V: after A's advance less its side bearing
    // (750 - 6), kerned by -187, plus the offset.
    const Text text = timesRoman(U"AV", 1.0, {0.1, 0.05, 0.3});
    ASSERT_EQ(text.layout->glyphs.size(), 2u);
    EXPECT_DOUBLE_EQ(text.layout->glyphs[0].offset.x, -0.006);
    EXPECT_DOUBLE_EQ(text.layout->glyphs[0].offset.y, 0.0);
    EXPECT_NEAR(text.layout->glyphs[1].offset.x, 0.744 + 0.1 - 0.187, 1e-12);
    EXPECT_NEAR(text.layout->glyphs[1].offset.y, 0.05, 1e-12);
}

TEST(Text, SpacesAdvanceButDrawNothing) {
    REQUIRE_FONTS();
    const Text text = timesRoman(U"I I", 1.0);
    ASSERT_EQ(text.layout->glyphs.size(), 2u);
    ASSERT_EQ(text.layout->characterBoxes.size(), 3u);
    // I: 342 - 23, then the space's 254 (its side bearing is 0), then I's side bearing less its edge.
    EXPECT_NEAR(text.layout->glyphs[1].offset.x, 0.319 + 0.254, 1e-12);
}

TEST(Text, BoundsAsPovRayPrintsThem) {
    REQUIRE_FONTS();
    // min_extent and max_extent of text { ttf "timrom.ttf" "A" 0.3, 0 } in POV-Ray 3.7.
    SceneObject object;
    object.shape = timesRoman(U"A", 0.3);
    object.transform = textTurn();
    const BoundingBox box = bounds(object);
    expectVec(box.minimum, {-0.00001215, -0.00000524, -0.00001385}, 6e-9);
    expectVec(box.maximum, {0.73600525, 0.69601279, 0.30001315}, 6e-9);
}

// ---- Hits, normals, inside

TEST(Text, RayAcrossTheStemOfIMeetsBothWalls) {
    REQUIRE_FONTS();
    // I's stem runs from x = 119 to 223 units, y = 108 to 572; the glyph is moved left by 23.
    const Text text = timesRoman(U"I", 0.5);
    const auto hits = sortedHits(text, Ray{{-1, 0.3, 0.25}, {1, 0, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 1.096, 1e-12);
    EXPECT_NEAR(hits[1].distance, 1.2, 1e-12);
    // POV-Ray's normals turn the outline's direction clockwise: into a clockwise (outer) contour.
    expectVec(unit(hits[0].normal), {1, 0, 0});
    expectVec(unit(hits[1].normal), {-1, 0, 0});
}

TEST(Text, RayThroughTheCapsMeetsFrontAndBack) {
    REQUIRE_FONTS();
    const Text text = timesRoman(U"I", 0.5);
    const auto hits = sortedHits(text, Ray{{0.15, 0.3, -2}, {0, 0, 1}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_DOUBLE_EQ(hits[0].distance, 2.0);
    EXPECT_DOUBLE_EQ(hits[1].distance, 2.5);
    expectVec(hits[0].normal, {0, 0, -1});
    expectVec(hits[1].normal, {0, 0, 1});
}

TEST(Text, RaysBesideOrPastTheGlyphMiss) {
    REQUIRE_FONTS();
    const Text text = timesRoman(U"I", 0.5);
    EXPECT_TRUE(sortedHits(text, Ray{{0.05, 0.3, -2}, {0, 0, 1}}).empty());  // left of the stem
    EXPECT_TRUE(sortedHits(text, Ray{{-1, 0.9, 0.25}, {1, 0, 0}}).empty());  // above the letter
    EXPECT_TRUE(sortedHits(text, Ray{{-1, 0.3, 0.75}, {1, 0, 0}}).empty());  // behind its back cap
    // Starting inside, only the far wall is ahead.
    const auto from = sortedHits(text, Ray{{0.15, 0.3, 0.25}, {1, 0, 0}});
    ASSERT_EQ(from.size(), 1u);
    EXPECT_NEAR(from[0].distance, 0.05, 1e-12);
}

TEST(Text, InsideIsWithinTheOutlineAndTheThickness) {
    REQUIRE_FONTS();
    const Text text = timesRoman(U"I", 0.5);
    EXPECT_TRUE(textInside(text, {0.15, 0.3, 0.25}));
    EXPECT_FALSE(textInside(text, {0.05, 0.3, 0.25}));
    EXPECT_FALSE(textInside(text, {0.15, 0.3, 0.6}));
    EXPECT_FALSE(textInside(text, {0.15, 0.3, -0.01}));
    EXPECT_FALSE(textInside(text, {0.15, 0.75, 0.25}));
}

// A unit square whose top is the arc from (1, 1) to (0, 1) pulled by (0.5, 2): it peaks at
// (0.5, 1.5). Counter-clockwise, so POV-Ray's normals face out.
Glyph archedSquare() {
    Glyph glyph;
    GlyphContour contour;
    contour.points = {{0, 0}, {1, 0}, {1, 1}, {0.5, 2}, {0, 1}, {0, 0}};
    contour.onCurve = {true, true, true, false, true, true};
    glyph.contours.push_back(contour);
    return glyph;
}

TEST(Text, GlyphsAreCutIntoLinesAndArcs) {
    const GlyphShape shape = glyphShape(archedSquare());
    ASSERT_EQ(shape.segments.size(), 4u);
    EXPECT_FALSE(shape.segments[0].curve);
    EXPECT_TRUE(shape.segments[2].curve);
    EXPECT_EQ(shape.segments[2].p0, glm::dvec2(1, 1));
    EXPECT_EQ(shape.segments[2].p2, glm::dvec2(0, 1));
    EXPECT_TRUE(insideGlyph(shape, 0.5, 1.4));
    EXPECT_FALSE(insideGlyph(shape, 0.5, 1.6));
    EXPECT_TRUE(insideGlyph(shape, 0.1, 0.5));
    EXPECT_FALSE(insideGlyph(shape, 1.1, 0.5));
    // Two control points in a row have the on-curve point half way between them.
    Glyph wave;
    wave.contours.push_back({{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}, {true, false, false, true, true}});
    const GlyphShape waved = glyphShape(wave);
    ASSERT_EQ(waved.segments.size(), 3u);
    EXPECT_EQ(waved.segments[0].p2, glm::dvec2(1, 0.5));
    EXPECT_EQ(waved.segments[1].p0, glm::dvec2(1, 0.5));
}

TEST(Text, RayMeetsAnArcWithItsNormal) {
    auto layout = std::make_shared<TextLayout>();
    layout->shapes.push_back(std::make_unique<GlyphShape>(glyphShape(archedSquare())));
    PlacedGlyph placed;
    placed.shape = layout->shapes.back().get();
    placed.reach = {{-1, -1, -1}, {2, 3, 2}};
    layout->glyphs.push_back(placed);
    layout->thickness = 1.0;
    Text text;
    text.thickness = 1.0;
    text.layout = layout;
    // Down through the arc's peak and out through the bottom.
    const auto hits = sortedHits(text, Ray{{0.5, 3, 0.5}, {0, -1, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 1.5, 1e-12);
    expectVec(unit(hits[0].normal), {0, 1, 0});
    EXPECT_NEAR(hits[1].distance, 3.0, 1e-12);
    expectVec(unit(hits[1].normal), {0, -1, 0});
    // A ray that passes above the peak misses.
    EXPECT_TRUE(sortedHits(text, Ray{{-1, 1.6, 0.5}, {1, 0, 0}}).empty());
    // Across the arc's shoulders at y = 1.375: x(s) = 1 - s where y(s) = 1 + 2s - 2s^2, s = 1/4, 3/4.
    const auto across = sortedHits(text, Ray{{-1, 1.375, 0.5}, {1, 0, 0}});
    ASSERT_EQ(across.size(), 2u);
    EXPECT_NEAR(across[0].distance, 1.25, 1e-12);
    EXPECT_NEAR(across[1].distance, 1.75, 1e-12);
}

TEST(Text, ObjectWithTheTurnHitsWhereTheGlyphIs) {
    REQUIRE_FONTS();
    // Through the scene's object, which carries POV-Ray's 0.001-degree turn: still the stem's caps.
    SceneObject object;
    object.shape = timesRoman(U"I", 0.5);
    object.transform = textTurn();
    std::vector<SurfaceHit> hits;
    allHits(object, Ray{{0.15, 0.3, -2}, {0, 0, 1}}, 1e-9, INFINITY, hits);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_TRUE(inside(object, {0.15, 0.3, 0.25}));
    EXPECT_FALSE(inside(object, {0.05, 0.3, 0.25}));
}

}  // namespace
}  // namespace povtrace
