// A pattern's kind parameters and warps are shared by its copies until one of them is changed
// (scene/pattern.h): copies stay cheap and small, and changing one never changes another.

#include "parser/parser.h"
#include "scene/texture_transform.h"

#include "tests/scene_text.h"

#include <gtest/gtest.h>

#include <string>

namespace povtrace {
namespace {

Scene parse(const std::string& text) { return parseSceneText(text).scene; }

const Pattern& pigmentPattern(const Scene& scene, std::size_t object) {
    return scene.objects.at(object).texture->top().pigment.pattern;
}

TEST(PatternSharing, PatternsOfKindsWithoutParametersShareOneDefault) {
    const Pattern plain = makePattern(PatternKind::Plain);
    const Pattern bozo = makePattern(PatternKind::Bozo);
    EXPECT_EQ(&*plain.parameters, &*bozo.parameters);
    EXPECT_EQ(&*plain.warps, &*bozo.warps);
    EXPECT_EQ(bozo.parameters->tilingNumber, 1);  // POV-Ray's defaults still read through the handle
    EXPECT_EQ(bozo.parameters->brick.mortar, 0.5);
}

TEST(PatternSharing, EditingACopyLeavesTheOriginal) {
    Pattern spiral = makePattern(PatternKind::Spiral1);
    spiral.parameters.edit().arms = 3;
    Pattern copy = spiral;
    EXPECT_EQ(&*copy.parameters, &*spiral.parameters);
    copy.parameters.edit().arms = 5;
    EXPECT_NE(&*copy.parameters, &*spiral.parameters);
    EXPECT_EQ(spiral.parameters->arms, 3);
    EXPECT_EQ(copy.parameters->arms, 5);
}

TEST(PatternSharing, TransformingACopyMovesOnlyThatCopy) {
    Pigment pigment;
    pigment.pattern = makePattern(PatternKind::Gradient);
    const Pigment original = pigment;
    transformPigment(pigment, Transform::scaling({2, 2, 2}));
    EXPECT_EQ(pigment.pattern.warps->warps.size(), 1u);
    EXPECT_TRUE(original.pattern.warps->warps.empty());
}

TEST(PatternSharing, ObjectsWearingOneDeclaredPigmentShareItsParameters) {
    const Scene scene = parse(R"(
        #declare P = pigment { crackle metric 3 color_map { [0 rgb 0] [1 rgb 1] } }
        sphere { 0, 1 pigment { P } }
        sphere { 0, 1 pigment { P } }
        sphere { 0, 1 pigment { P metric 1 } }
    )");
    const Pattern& first = pigmentPattern(scene, 0);
    const Pattern& second = pigmentPattern(scene, 1);
    const Pattern& changed = pigmentPattern(scene, 2);
    EXPECT_EQ(&*first.parameters, &*second.parameters);
    EXPECT_EQ(first.parameters->crackle.metric, 3.0);
    EXPECT_EQ(changed.parameters->crackle.metric, 1.0);
    EXPECT_EQ(second.parameters->crackle.metric, 3.0);
}

TEST(PatternSharing, ParsedModifiersLandInTheirOwnPattern) {
    const Scene scene = parse(R"(
        sphere { 0, 1 pigment { brick rgb 0, rgb 1 brick_size <1, 2, 3> mortar 0.25 } }
        sphere { 0, 1 pigment { brick rgb 0, rgb 1 } }
    )");
    EXPECT_EQ(pigmentPattern(scene, 0).parameters->brick.size, glm::dvec3(1, 2, 3));
    EXPECT_EQ(pigmentPattern(scene, 0).parameters->brick.mortar, 0.25);
    EXPECT_EQ(pigmentPattern(scene, 1).parameters->brick.size, glm::dvec3(8.0, 3.0, 4.5));
    EXPECT_EQ(pigmentPattern(scene, 1).parameters->brick.mortar, 0.5);
}

// Budgets on x86-64 with libstdc++, so that a new inline member shows up here: before these
// handles a Pattern was 856 bytes and a Texture 2232.
TEST(PatternSharing, TheSceneModelStaysSmall) {
    EXPECT_LE(sizeof(Pattern), 80u);
    EXPECT_LE(sizeof(Pigment), 160u);
    EXPECT_LE(sizeof(Normal), 128u);
    EXPECT_LE(sizeof(Finish), 272u);
    EXPECT_LE(sizeof(Texture), 568u);
    EXPECT_LE(sizeof(SceneObject), 888u);  // 880 before its Transform kept whether it is the identity
}

}  // namespace
}  // namespace povtrace
