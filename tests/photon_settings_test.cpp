// global_settings { photons { } } and the photons blocks of objects and lights, as parsed: POV-Ray's
// defaults where nothing is said, and 'off' told apart from not given.

#include "parser/parser.h"

#include "tests/scene_text.h"

#include <gtest/gtest.h>

#include <string>

namespace povtrace {
namespace {

Scene parse(const std::string& text) { return parseSceneText(text).scene; }

TEST(PhotonSettings, NoBlockNoPhotons) {
    EXPECT_FALSE(parse("global_settings { assumed_gamma 1 }\n").globals.photons.has_value());
}

TEST(PhotonSettings, DefaultsArePOVRays) {
    const Scene scene = parse("global_settings { photons { spacing 0.05 } }\n");
    ASSERT_TRUE(scene.globals.photons.has_value());
    const PhotonSettings& p = *scene.globals.photons;
    EXPECT_DOUBLE_EQ(p.spacing, 0.05);
    EXPECT_EQ(p.gatherMin, 20);
    EXPECT_EQ(p.gatherMax, 100);
    EXPECT_DOUBLE_EQ(p.jitter, 0.4);
    EXPECT_DOUBLE_EQ(p.autostop, 0.5);
    EXPECT_DOUBLE_EQ(p.expandTolerance, 0.2);
    EXPECT_EQ(p.expandMin, 40);
    EXPECT_DOUBLE_EQ(p.gatherRadius, 0.0);
    EXPECT_FALSE(p.maxTraceLevel.has_value());
}

TEST(PhotonSettings, EveryItemIsRead) {
    const Scene scene = parse(
        "global_settings { photons { spacing 0.02 gather 10, 50 jitter 0 max_trace_level 4 adc_bailout 0.01\n"
        "  autostop 0.2 expand_thresholds 0.1, 30 radius 0.5, 2, , 3 } }\n");
    const PhotonSettings& p = *scene.globals.photons;
    EXPECT_EQ(p.gatherMin, 10);
    EXPECT_EQ(p.gatherMax, 50);
    EXPECT_DOUBLE_EQ(p.jitter, 0.0);
    EXPECT_EQ(p.maxTraceLevel, 4);
    EXPECT_DOUBLE_EQ(*p.adcBailout, 0.01);
    EXPECT_DOUBLE_EQ(p.autostop, 0.2);
    EXPECT_DOUBLE_EQ(p.expandTolerance, 0.1);
    EXPECT_EQ(p.expandMin, 30);
    EXPECT_DOUBLE_EQ(p.gatherRadius, 0.5);
    EXPECT_DOUBLE_EQ(p.gatherRadiusMultiplier, 2.0);
    EXPECT_DOUBLE_EQ(p.mediaGatherRadius, 0.0);  // left out
    EXPECT_DOUBLE_EQ(p.mediaGatherRadiusMultiplier, 3.0);
}

TEST(PhotonSettings, OffIsNotUnset) {
    const Scene scene = parse(
        "light_source { <0, 9, 0> rgb 1 photons { reflection off } }\n"
        "sphere { 0, 1 photons { target 0.5 refraction on collect off } }\n"
        "sphere { 0, 1 }\n");
    const LightPhotons& light = scene.lights.at(0).photons;
    EXPECT_EQ(light.reflection, false);
    EXPECT_FALSE(light.refraction.has_value());
    const ObjectPhotons& target = scene.objects.at(0).photons;
    EXPECT_TRUE(target.given);
    EXPECT_TRUE(target.target);
    EXPECT_DOUBLE_EQ(target.spacingMultiplier, 0.5);
    EXPECT_EQ(target.refraction, true);
    EXPECT_FALSE(target.reflection.has_value());
    EXPECT_FALSE(target.collect);
    const ObjectPhotons& plain = scene.objects.at(1).photons;
    EXPECT_FALSE(plain.given);
    EXPECT_TRUE(plain.collect);
}

TEST(PhotonSettings, ASplitUnionsChildrenKeepItsPhotons) {
    const Scene scene = parse("union { sphere { 0, 1 } sphere { x, 1 } photons { target reflection on } }\n");
    ASSERT_EQ(scene.objects.size(), 2u);
    for (const SceneObject& child : scene.objects) {
        EXPECT_TRUE(child.photons.target);
        EXPECT_EQ(child.photons.reflection, true);
    }
}

}  // namespace
}  // namespace povtrace
