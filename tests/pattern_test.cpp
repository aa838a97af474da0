// Pattern values (texture/pattern_value.h, texture/warps.h) against POV-Ray's own. Every expected value
// is what povray 3.7.0 (Debian 12) printed, with str(F(x, y, z), 0, 12), for the pattern function
// `function { pattern { PATTERN } }` at the four points below: its value after warps, frequency,
// phase and wave shape, which is what a pigment's map is looked up with.

#include "lexer/source.h"
#include "parser/parser.h"
#include "texture/normal_perturbation.h"
#include "texture/pattern_value.h"
#include "texture/warps.h"
#include "texture/waveforms.h"

#include <gtest/gtest.h>

#include <array>
#include <string>

namespace povtrace {
namespace {

constexpr std::array<glm::dvec3, 4> kPoints = {
    glm::dvec3{0.3, 0.2, 0.1}, glm::dvec3{-1.7, 2.25, 0.6}, glm::dvec3{5.5, -3.1, 12.2}, glm::dvec3{0.01, 0.02, -0.4}};

// Points in the x-y plane, where the fractals are.
constexpr std::array<glm::dvec3, 4> kPlanePoints = {
    glm::dvec3{-0.5, 0.3, 0}, glm::dvec3{0.25, 0.55, 0}, glm::dvec3{-1.2, 0.1, 0}, glm::dvec3{0.1, -0.9, 0}};

// The pattern of `pigment { PATTERN }`, as the parser reads it.
Pattern parsePattern(const std::string& pattern) {
    SourceManager sources;
    const FileId file = sources.add("pattern_test.pov", "#version 3.7; plane { y, 0 pigment { " + pattern + " } }");
    const ParseResult result = parseScene(sources, file, ParseOptions{});
    return result.scene.objects.at(0).texture->top().pigment.pattern;
}

void expectValues(const std::string& pattern, const std::array<double, 4>& expected,
                  const std::array<glm::dvec3, 4>& points = kPoints) {
    SCOPED_TRACE(pattern);
    const Pattern parsed = parsePattern(pattern);
    ASSERT_TRUE(canEvaluate(parsed)) << unevaluatedPart(parsed);
    const LookupSettings settings;
    for (std::size_t i = 0; i < points.size(); ++i)
        EXPECT_NEAR(patternValue(parsed, patternPoint(parsed, points[i]), settings), expected[i], 1e-11) << "point " << i;
}

TEST(PatternValue, NoisePatterns) {
    expectValues("bozo", {0.373438962488, 0.663396605620, 0.520043157641, 0.208336547256});
    expectValues("granite", {0.371002399522, 0.590381938713, 0.622657316043, 0.679236347997});
    expectValues("wrinkles", {0.321998498837, 0.646061256424, 0.380647639168, 0.215364281058});
}

TEST(PatternValue, TurbulentPatterns) {
    expectValues("agate", {0.370484161213, 0.976760365234, 0.840755827666, 0.904946179960});
    expectValues("marble turbulence 0.5", {0.772420173885, 0.134223677245, 0.247594545101, 0.463533191504});
    expectValues("wood turbulence 0.3", {0.441562870512, 0.904589165490, 0.299314262617, 0.362257016810});
    expectValues("spiral1 2", {0.295424338715, 0.748121502260, 0.300151250988, 0.949554124249});
}

TEST(PatternValue, CellPatterns) {
    expectValues("crackle", {0.272295231906, 0.338916222907, 0.284463723904, 0.309356883312});
    expectValues("cells", {0.711818915326, 0.208934925264, 0.250753664644, 0.824241705472});
}

TEST(PatternValue, WavePatterns) {
    expectValues("ripples", {0.729252126974, 0.452698833100, 0.551894337136, 0.296682864188});
    expectValues("waves", {0.724810307741, 0.434478222105, 0.601570875842, 0.601074275832});
}

TEST(PatternValue, Quilted) {
    expectValues("quilted", {0.312364701074, 0.149555016332, 0.235751359842, 0.399947811580});
}

TEST(PatternValue, Warps) {
    // The repeat's block number is kept in single precision, which the second point shows.
    expectValues("gradient x warp { repeat x*0.7 flip x offset y }", {0.3, 0.300000083447, 0.100000083447, 0.01});
    expectValues("gradient x warp { black_hole <0.5,0,0>, 1.2 strength 0.8 }", {0.21, 0.30001, 0.5, 0.922437452951});
}

TEST(PatternValue, Fractals) {
    expectValues("mandel 40", {1.0, 1.0, 1.0, 0.075}, kPlanePoints);
    expectValues("mandel 40 exponent 5 exterior 6, 0.5", {1.0, 1.0, 0.845450922270, 0.672275768842}, kPlanePoints);
    expectValues("julia <0.353, 0.288>, 30 interior 1, 1", {0.2, 0.375209141157, 0.033333333333, 0.233333333333},
                 kPlanePoints);
    expectValues("magnet 1 mandel 30", {0.2, 1.0, 0.1, 1.0}, kPlanePoints);
}

TEST(PatternValue, MappingWarps) {
    expectValues("gradient x warp { toroidal major_radius 2 dist_exp 0.7 }",
                 {0.074108391087, 0.788907292735, 0.027362083611, 0.047713867742});
    expectValues("gradient y warp { cubic }", {0.611111111111, 0.788888888889, 0.457650273224, 0.508333333333});
}

TEST(Waveforms, MatchPovRay) {
    EXPECT_DOUBLE_EQ(povFloor(-1.0), -2.0);  // POV-Ray's FLOOR of a negative whole number
    EXPECT_DOUBLE_EQ(povFloor(-0.5), -1.0);
    EXPECT_DOUBLE_EQ(povFloor(2.0), 2.0);
    EXPECT_NEAR(cycloidal(0.25), 1.0, 1e-15);
    EXPECT_NEAR(cycloidal(-0.25), -1.0, 1e-15);
    EXPECT_DOUBLE_EQ(triangleWave(0.25), 0.5);
    EXPECT_DOUBLE_EQ(triangleWave(-0.25), 0.5);
}

TEST(PatternValue, ReportsWhatCannotBeLookedUp) {
    EXPECT_EQ(unevaluatedPart(makePattern(PatternKind::Bozo)), "");
    EXPECT_EQ(unevaluatedPart(makePattern(PatternKind::Plain)), "");
    // slope and aoi read the surface, which the renderer passes to pigments and texture maps.
    EXPECT_EQ(unevaluatedPart(makePattern(PatternKind::Slope)), "");
    EXPECT_EQ(unevaluatedPart(makePattern(PatternKind::Aoi)), "");
}

TEST(PatternValue, SurfacePatternsReadTheSurface) {
    Pattern aoi = makePattern(PatternKind::Aoi);
    aoi.frequency = 0.0;
    const SurfacePoint headOn{glm::dvec3(0.0), glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0)};
    const SurfacePoint grazing{glm::dvec3(0.0), glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0)};
    EXPECT_DOUBLE_EQ(patternValue(aoi, glm::dvec3(0.0), {}, &headOn), 1.0);
    EXPECT_DOUBLE_EQ(patternValue(aoi, glm::dvec3(0.0), {}, &grazing), 0.5);
    EXPECT_DOUBLE_EQ(patternValue(aoi, glm::dvec3(0.0)), 0.0);  // no surface: 0, as in POV-Ray
    Pattern slope = makePattern(PatternKind::Slope);
    slope.parameters.edit().slope.slope = glm::dvec3(0, 1, 0);
    slope.frequency = 0.0;
    EXPECT_DOUBLE_EQ(patternValue(slope, glm::dvec3(0.0), {}, &grazing), 1.0 - 1e-10);  // facing up: the top
}

TEST(PatternValue, AoiIsTheAngleToTheRayOverPi) {
    Pattern aoi = makePattern(PatternKind::Aoi);
    aoi.frequency = 0.0;
    // A ray 60 degrees off the normal's opposite: cos = -1/2, the angle 2 pi / 3.
    const SurfacePoint oblique{glm::dvec3(0.0), glm::dvec3(0, 1, 0), glm::dvec3(0, -0.5, std::sqrt(3.0) / 2)};
    EXPECT_NEAR(patternValue(aoi, glm::dvec3(0.0), {}, &oblique), 2.0 / 3.0, 1e-12);
}

TEST(PatternValue, SlopeWithAltitudeSharesByTheDirectionsLengths) {
    Pattern slope = makePattern(PatternKind::Slope);
    slope.frequency = 0.0;
    slope.parameters.edit().slope.slope = glm::dvec3(0, 1, 0);     // length 1: a third of the value
    slope.parameters.edit().slope.altitude = glm::dvec3(0, 2, 0);  // length 2: two thirds
    // A vertical wall: the normal is level, half way up the slope's range.
    const SurfacePoint wall{glm::dvec3(0.0), glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0)};
    EXPECT_NEAR(patternValue(slope, glm::dvec3(0, 0.3, 0), {}, &wall), 0.5 / 3 + 0.3 * 2 / 3, 1e-12);
    // With ranges: the slope's 0.5 within [0.25, 0.75] is 0.5; the height 0.3 within [-1, 1] is 0.65.
    slope.parameters.edit().slope.slopeRange = {0.25, 0.75};
    slope.parameters.edit().slope.altitudeRange = {-1.0, 1.0};
    EXPECT_NEAR(patternValue(slope, glm::dvec3(0, 0.3, 0), {}, &wall), 0.5 / 3 + 0.65 * 2 / 3, 1e-12);
}

TEST(PatternValue, NormalsStillReportSlope) {
    // The normal perturbation looks patterns up without the surface.
    Normal normal;
    normal.pattern = makePattern(PatternKind::Slope);
    EXPECT_EQ(unevaluatedPart(normal), "slope");
    normal.pattern = makePattern(PatternKind::Bozo);
    EXPECT_EQ(unevaluatedPart(normal), "");
}

}  // namespace
}  // namespace povtrace
