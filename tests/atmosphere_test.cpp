// fog, rainbow and sky_sphere: what the parser leaves in the scene model (POV-Ray's defaults and
// derived values, from its Parse_Fog, Parse_Rainbow and Parse_Skysphere) and what render/atmosphere.h
// makes of a ray with them (POV-Ray's ComputeFog, ComputeRainbow and ComputeSky). The expected colours
// are worked out by hand from those formulas; each test says how.

#include "lexer/diagnostic.h"
#include "parser/parser.h"
#include "render/atmosphere.h"

#include "tests/scene_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace povtrace {
namespace {

constexpr double kTolerance = 1e-12;
constexpr double kDegree = std::numbers::pi / 180.0;

Scene parse(const std::string& text) { return parseSceneText(text).scene; }

void expectColor(const Color& actual, const glm::dvec3& rgb, double filter, double transmit) {
    EXPECT_NEAR(actual.rgb.r, rgb.r, kTolerance);
    EXPECT_NEAR(actual.rgb.g, rgb.g, kTolerance);
    EXPECT_NEAR(actual.rgb.b, rgb.b, kTolerance);
    EXPECT_NEAR(actual.filter, filter, kTolerance);
    EXPECT_NEAR(actual.transmit, transmit, kTolerance);
}

const Ray kAlongZ{glm::dvec3(0.0), glm::dvec3(0, 0, 1)};
const Color kWhiteHalfClear{glm::dvec3(1.0), 0.0, 0.5};

// ---------------------------------------------------------------------------------------------------
// The scene model

TEST(AtmosphereModel, FogDefaultsAndItems) {
    const Scene scene = parse("fog { distance 10 rgbft <0.1, 0.2, 0.3, 0.4, 0.5> }\n"
                              "fog { fog_type 2 fog_offset 1 fog_alt 2 turb_depth 0.3 octaves 20 up x rotate 90*z }");
    ASSERT_EQ(scene.fogs.size(), 2u);
    const Fog& plain = scene.fogs[0];
    EXPECT_EQ(plain.type, 1);
    EXPECT_EQ(plain.distance, 10.0);
    EXPECT_EQ(plain.color.filter, 0.4);
    EXPECT_EQ(plain.color.transmit, 0.5);
    EXPECT_FALSE(plain.turbulence.has_value());
    EXPECT_EQ(plain.turbulenceDepth, 0.5);
    EXPECT_EQ(plain.up, glm::dvec3(0, 1, 0));
    const Fog& ground = scene.fogs[1];
    EXPECT_EQ(ground.type, 2);
    EXPECT_EQ(ground.offset, 1.0);
    EXPECT_EQ(ground.altitude, 2.0);
    EXPECT_EQ(ground.turbulenceDepth, 0.3);
    ASSERT_TRUE(ground.turbulence.has_value());
    EXPECT_EQ(ground.turbulence->octaves, 10);  // clamped, as POV-Ray does
    EXPECT_EQ(ground.turbulence->amount, glm::dvec3(0.0));
    // up x, turned 90 degrees about z: y.
    EXPECT_NEAR(ground.up.x, 0.0, kTolerance);
    EXPECT_NEAR(ground.up.y, 1.0, kTolerance);
}

TEST(AtmosphereModel, FogCopiesADeclaredFog) {
    const Scene scene = parse("#declare F = fog { distance 3 rgb 1 }\nfog { F fog_type 2 }");
    ASSERT_EQ(scene.fogs.size(), 1u);
    EXPECT_EQ(scene.fogs[0].distance, 3.0);
    EXPECT_EQ(scene.fogs[0].type, 2);
    EXPECT_EQ(scene.fogs[0].color.rgb, glm::dvec3(1.0));
}

TEST(AtmosphereModel, RainbowDerivedValues) {
    const Scene scene = parse("rainbow { direction <0, 0, 2> angle 42 width 10 up <0, 1, 1> arc_angle 120 "
                              "color_map { [0 rgb 0] [1 rgb 1] } }");
    ASSERT_EQ(scene.rainbows.size(), 1u);
    const Rainbow& r = scene.rainbows[0];
    EXPECT_NEAR(r.angle, 37.0 * kDegree, kTolerance);  // the inner edge: angle - width / 2
    EXPECT_NEAR(r.width, 10.0 * kDegree, kTolerance);
    EXPECT_NEAR(r.arcAngle, 60.0 * kDegree, kTolerance);  // half the arc
    EXPECT_NEAR(r.falloffAngle, r.arcAngle, kTolerance);  // arc_angle alone sets both
    EXPECT_EQ(r.falloffWidth, 0.0);
    EXPECT_EQ(r.distance, 1e7);
    EXPECT_NEAR(glm::length(r.direction - glm::dvec3(0, 0, 1)), 0.0, kTolerance);
    // up made perpendicular to the direction; right = up x direction.
    EXPECT_NEAR(glm::length(r.up - glm::dvec3(0, 1, 0)), 0.0, kTolerance);
    EXPECT_NEAR(glm::length(r.right - glm::dvec3(1, 0, 0)), 0.0, kTolerance);
    ASSERT_TRUE(r.pigment.has_value());
    EXPECT_EQ(r.pigment->pattern.kind, PatternKind::Gradient);
}

TEST(AtmosphereModel, RainbowWithoutAnglesHasNoArc) {
    const Scene scene = parse("rainbow { direction z }");
    ASSERT_EQ(scene.rainbows.size(), 1u);
    EXPECT_EQ(scene.rainbows[0].arcAngle, 180.0);  // POV-Ray's default, never converted
    EXPECT_EQ(scene.rainbows[0].falloffAngle, 180.0);
    EXPECT_FALSE(scene.rainbows[0].pigment.has_value());
}

TEST(AtmosphereModel, RainbowErrors) {
    EXPECT_THROW(parse("rainbow { angle 42 }"), SceneError);                 // direction zero
    EXPECT_THROW(parse("rainbow { direction z up -z }"), SceneError);        // co-linear
    EXPECT_THROW(parse("rainbow { direction z up 0 }"), SceneError);         // up zero
    EXPECT_THROW(parse("rainbow { direction z arc_angle 361 }"), SceneError);
    EXPECT_THROW(parse("rainbow { direction z arc_angle 90 falloff_angle 100 }"), SceneError);
}

TEST(AtmosphereModel, SkySphereLayersAndTheLastOneWins) {
    const Scene scene = parse("sky_sphere { pigment { rgb 1 } }\n"
                              "sky_sphere { pigment { rgb x } pigment { rgb y } emission rgb <1, 2, 3> translate y }");
    ASSERT_TRUE(scene.skySphere.has_value());
    EXPECT_EQ(scene.skySphere->pigments.size(), 2u);
    EXPECT_EQ(scene.skySphere->emission, glm::dvec3(1, 2, 3));
    EXPECT_EQ(scene.skySphere->transform.matrix[3][1], 1.0);
    EXPECT_THROW(parse("sky_sphere { }"), SceneError);
}

TEST(AtmosphereModel, DeclaredAtmosphereStaysOutOfTheScene) {
    const Scene scene = parse("#declare F = fog { distance 1 }\n#declare R = rainbow { direction z }\n"
                              "#declare S = sky_sphere { pigment { rgb 1 } }");
    EXPECT_TRUE(scene.fogs.empty());
    EXPECT_TRUE(scene.rainbows.empty());
    EXPECT_FALSE(scene.skySphere.has_value());
}

// ---------------------------------------------------------------------------------------------------
// Fog

TEST(Fog, ConstantFogOverADepth) {
    Fog fog;
    fog.distance = 10.0;
    fog.color.rgb = {0.5, 0.6, 0.7};
    // Over a depth of one fog distance e^-1 of the light is left; the rest is the fog's colour.
    const double att = std::exp(-1.0);
    const Color c = applyFogs({fog}, kAlongZ, 10.0, kWhiteHalfClear, false, LookupSettings{});
    expectColor(c, (1.0 - att) * glm::dvec3(0.5, 0.6, 0.7) + att, 0.0, 0.5 * att);
    // A shadow ray only loses light.
    expectColor(applyFogs({fog}, kAlongZ, 10.0, kWhiteHalfClear, true, LookupSettings{}), glm::dvec3(att), 0.0,
                0.5 * att);
}

TEST(Fog, TransmitIsTheLeastThatGetsThroughAndFilterTints) {
    Fog fog;
    fog.distance = 1.0;
    fog.color = {glm::dvec3(0.5, 0.25, 1.0), 1.0, 0.5};
    // exp(-10) < 0.5: the transmit 0.5 gets through, tinted by the filtered colour.
    const Color c = applyFogs({fog}, kAlongZ, 10.0, Color{glm::dvec3(1.0)}, false, LookupSettings{});
    expectColor(c, 0.5 * glm::dvec3(0.5, 0.25, 1.0) + 0.5 * glm::dvec3(0.5, 0.25, 1.0), 0.0, 0.0);
}

TEST(Fog, ZeroDistanceIsNoFog) {
    Fog fog;
    fog.color.rgb = glm::dvec3(1.0);
    expectColor(applyFogs({fog}, kAlongZ, 5.0, kWhiteHalfClear, false, LookupSettings{}), glm::dvec3(1.0), 0.0, 0.5);
}

TEST(Fog, GroundFogThinsOutAboveItsOffset) {
    Fog fog;
    fog.type = 2;
    fog.distance = 1.0;
    fog.altitude = 1.0;
    // Straight up from height 0 to 1: the mean density is atan(1) / 1 = pi / 4.
    const Ray up{glm::dvec3(0.0), glm::dvec3(0, 1, 0)};
    EXPECT_NEAR(fogTransmittance(fog, up, 0.0, 1.0, LookupSettings{}), std::exp(-std::numbers::pi / 4.0), kTolerance);
    // Below the offset it is as thick as constant fog.
    fog.offset = 5.0;
    EXPECT_NEAR(fogTransmittance(fog, up, 0.0, 1.0, LookupSettings{}), std::exp(-1.0), kTolerance);
    // Level at height 2 above the offset: density 1 / (2^2 + 1).
    fog.offset = 0.0;
    const Ray level{glm::dvec3(0, 2, 0), glm::dvec3(0, 0, 1)};
    EXPECT_NEAR(fogTransmittance(fog, level, 0.0, 3.0, LookupSettings{}), std::exp(-3.0 / 5.0), kTolerance);
}

TEST(Fog, TwoFogsMultiplyTheirTransmittanceAndAddTheirColours) {
    Fog red, blue;
    red.distance = 1.0;
    red.color.rgb = {1, 0, 0};
    blue.distance = 2.0;
    blue.color.rgb = {0, 0, 1};
    const double a = std::exp(-1.0), b = std::exp(-0.5);
    const Color c = applyFogs({red, blue}, kAlongZ, 1.0, Color{glm::dvec3(0.0)}, false, LookupSettings{});
    expectColor(c, glm::dvec3(1.0 - a, 0.0, 1.0 - b), 0.0, 0.0);
}

// ---------------------------------------------------------------------------------------------------
// Rainbow

TEST(Rainbow, ColourMapAcrossTheBow) {
    const Scene scene = parse("rainbow { direction z angle 40 width 10 "
                              "color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } }");
    // 40 degrees from the antisolar point: the middle of the bow, index (40 - 35) / 10.
    const Ray ray{glm::dvec3(0.0), glm::dvec3(0.0, std::sin(40 * kDegree), std::cos(40 * kDegree))};
    const auto never = []() -> double { ADD_FAILURE() << "no jitter, no random numbers"; return 0.0; };
    // Nothing hit: the rainbow is all there is.
    expectColor(applyRainbows(scene.rainbows, ray, kNoHitDepth, kWhiteHalfClear, LookupSettings{}, never),
                glm::dvec3(0.5, 0.0, 0.5), 0.0, 0.0);
    // At the rainbow's distance, e^-1 of what is behind shows through.
    const double k = std::exp(-1.0);
    expectColor(applyRainbows(scene.rainbows, ray, 1e7, kWhiteHalfClear, LookupSettings{}, never),
                k * glm::dvec3(1.0) + (1.0 - k) * glm::dvec3(0.5, 0.0, 0.5), 0.0, 0.0);
    // Outside the bow, or facing away from it, nothing changes.
    expectColor(applyRainbows(scene.rainbows, kAlongZ, kNoHitDepth, kWhiteHalfClear, LookupSettings{}, never),
                glm::dvec3(1.0), 0.0, 0.5);
    const Ray back{glm::dvec3(0.0), glm::dvec3(0, 0, -1)};
    expectColor(applyRainbows(scene.rainbows, back, kNoHitDepth, kWhiteHalfClear, LookupSettings{}, never),
                glm::dvec3(1.0), 0.0, 0.5);
}

TEST(Rainbow, ArcEndsAndFallsOff) {
    const Scene scene = parse("rainbow { direction z angle 40 width 10 arc_angle 120 falloff_angle 60 "
                              "color_map { [0 rgb 1] [1 rgb 1] } }");
    const Rainbow& r = scene.rainbows.at(0);
    // Seen 45 degrees off the rainbow's up vector (x = y across the bow): fade (45 - 30) / 30, smoothed.
    const double across = std::sin(40 * kDegree) / std::sqrt(2.0);
    const Ray ray{glm::dvec3(0.0), glm::dvec3(across, across, std::cos(40 * kDegree))};
    const auto none = [] { return 0.0; };
    double fade = (45.0 - 30.0) / 30.0;
    fade = (3.0 - 2.0 * fade) * fade * fade;
    const Color c = applyRainbows({r}, ray, kNoHitDepth, Color{glm::dvec3(0.0)}, LookupSettings{}, none);
    expectColor(c, glm::dvec3(1.0 - fade), 0.0, 0.0);
    // Beyond the arc's half angle of 60 degrees: no rainbow.
    const Ray side{glm::dvec3(0.0), glm::dvec3(std::sin(40 * kDegree), 0.0, std::cos(40 * kDegree))};
    expectColor(applyRainbows({r}, side, kNoHitDepth, Color{glm::dvec3(0.0)}, LookupSettings{}, none), glm::dvec3(0.0),
                0.0, 0.0);
}

TEST(Rainbow, JitterMovesTheIndex) {
    const Scene scene = parse("rainbow { direction z angle 40 width 10 jitter 0.25 "
                              "color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } }");
    const Ray ray{glm::dvec3(0.0), glm::dvec3(0.0, std::sin(40 * kDegree), std::cos(40 * kDegree))};
    // random 1 moves the index by +jitter: 0.5 + 0.25.
    const Color c = applyRainbows(scene.rainbows, ray, kNoHitDepth, Color{}, LookupSettings{}, [] { return 1.0; });
    expectColor(c, glm::dvec3(0.25, 0.0, 0.75), 0.0, 0.0);
}

// ---------------------------------------------------------------------------------------------------
// Sky

TEST(Sky, BackgroundAloneWithAndWithoutAlpha) {
    const Color background{glm::dvec3(0.2, 0.4, 0.6), 0.5, 0.25};
    // With or without an alpha channel (as POV-Ray 3.7.0.10 draws it), it shows 1 - filter - transmit
    // of its colour, and lets (rgb * filter + transmit) through.
    const double through = 0.297 * 0.35 + 0.589 * 0.45 + 0.114 * 0.55;
    for (const bool alpha : {false, true})
        expectColor(skyColor(std::nullopt, glm::dvec3(0, 0, 1), background, alpha, 3.7, LookupSettings{}),
                    glm::dvec3(0.05, 0.1, 0.15), 0.0, through);
    // POV-Ray 3.6's sky: the background as it is, or clear black with an alpha channel.
    expectColor(skyColor(std::nullopt, glm::dvec3(0, 0, 1), background, false, 3.6, LookupSettings{}),
                glm::dvec3(0.2, 0.4, 0.6), 0.5, 0.25);
    expectColor(skyColor(std::nullopt, glm::dvec3(0, 0, 1), background, true, 3.6, LookupSettings{}), glm::dvec3(0.0),
                0.0, 1.0);
}

TEST(Sky, LayersInFrontOfTheBackground) {
    const Scene scene = parse("sky_sphere { pigment { rgb 0.2 } pigment { rgb <1, 0.5, 0.25> transmit 0.5 } "
                              "emission 2 }");
    const Color background{glm::dvec3(0, 0, 1)};
    // The front (last) layer shows half its colour, times the emission; the opaque layer behind it
    // shows through the other half; the background not at all.
    const glm::dvec3 expected = glm::dvec3(1, 0.5, 0.25) * 0.5 * 2.0 + glm::dvec3(0.2) * 0.5 * 2.0;
    for (const double version : {3.7, 3.6})
        expectColor(skyColor(scene.skySphere, glm::dvec3(0, 0, 1), background, false, version, LookupSettings{}),
                    expected, 0.0, 0.0);
}

TEST(Sky, TransformMovesTheLookupPoint) {
    // A translated sky is looked up at the direction moved back: gradient y at 1 - 0.5.
    const Scene scene = parse("sky_sphere { pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } } "
                              "translate 0.5*y }");
    expectColor(skyColor(scene.skySphere, glm::dvec3(0, 1, 0), Color{}, false, 3.7, LookupSettings{}),
                glm::dvec3(0.5), 0.0, 0.0);
}

}  // namespace
}  // namespace povtrace
