// Normal perturbation against values worked out by hand from POV-Ray 3.7's Perturb_Normal.

#include "texture/normal_perturbation.h"
#include "texture/pattern_value.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace povtrace {
namespace {

TEST(NormalPerturbation, SlopeOfALinearPatternTiltsAgainstItsGradient) {
    // gradient x rises by 1 per unit along x. The tetrahedron of samples `accuracy` apart sees the
    // slope as 4/3 * accuracy * gradient; POV-Ray scales that by -5 * bump size * 0.02 / accuracy.
    Normal normal;
    normal.pattern = makePattern(PatternKind::Gradient);
    normal.pattern.parameters.edit().gradient = {1, 0, 0};
    normal.amount = 0.5;
    const glm::dvec3 bent = perturbedNormal(normal, {0.5, 0, 0}, {0, 0, -1}, LookupSettings{});
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.5 * 5.0 * 0.02 * 4.0 / 3.0, 0, -1));
    EXPECT_NEAR(bent.x, expected.x, 1e-7);
    EXPECT_NEAR(bent.y, expected.y, 1e-7);
    EXPECT_NEAR(bent.z, expected.z, 1e-7);
}

// A 5 x 5 grey picture whose value rises by `step` per column, as bump_map's heights.
Normal bumpMapOfRamp(double step) {
    auto picture = std::make_shared<Image>(5, 5);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) picture->at(x, y) = glm::vec4(glm::vec3(float(0.2 + step * x)), 1);
    Normal normal;
    normal.pattern = makePattern(PatternKind::BumpMap);
    normal.pattern.parameters.edit().image.fileType = "ppm";  // linear: the values are the heights
    normal.pattern.parameters.edit().image.picture = picture;
    normal.amount = 2.0;
    return normal;
}

TEST(NormalPerturbation, BumpMapOfAFlatPictureLeavesTheNormal) {
    const glm::dvec3 bent = perturbedNormal(bumpMapOfRamp(0.0), {0.5, 0.5, 0}, {0, 0, -1}, LookupSettings{});
    EXPECT_NEAR(bent.x, 0.0, 1e-12);
    EXPECT_NEAR(bent.y, 0.0, 1e-12);
    EXPECT_NEAR(bent.z, -1.0, 1e-12);
}

TEST(NormalPerturbation, BumpMapTiltsAgainstTheRiseAcrossThePicture) {
    // Heights 2 * 0.1 apart per pixel: the triangle (-1, h - 0.2, 1), (0, h, 0), (1, h + 0.2, 1) has
    // the normal (-0.2, 1, 0) normalised, in the frame (x, n, x cross n) of the surface normal n = -z.
    const glm::dvec3 bent = perturbedNormal(bumpMapOfRamp(0.1), {0.5, 0.5, 0}, {0, 0, -1}, LookupSettings{});
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.2, 0, -1));
    EXPECT_NEAR(bent.x, expected.x, 1e-6);
    EXPECT_NEAR(bent.y, expected.y, 1e-6);
    EXPECT_NEAR(bent.z, expected.z, 1e-6);
}

TEST(NormalPerturbation, NoBumpsLeaveTheNormal) {
    Normal normal;
    normal.pattern = makePattern(PatternKind::Bumps);
    normal.amount = 0.0;
    const glm::dvec3 bent = perturbedNormal(normal, {0.3, 0.7, 0.1}, {0, 1, 0}, LookupSettings{});
    EXPECT_NEAR(bent.y, 1.0, 1e-12);
}

TEST(NormalPerturbation, ScaledPatternsScaleTheirSlopes) {
    // The same gradient stretched twice along x rises half as fast: half the tilt.
    Normal normal;
    normal.pattern = makePattern(PatternKind::Gradient);
    normal.pattern.parameters.edit().gradient = {1, 0, 0};
    normal.pattern.warps.edit().warps.push_back(TransformWarp{Transform::scaling({2, 1, 1})});
    const glm::dvec3 bent = perturbedNormal(normal, {1.0, 0, 0}, {0, 0, -1}, LookupSettings{});
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.5 * 5.0 * 0.02 * 4.0 / 3.0 / 2.0, 0, -1));
    EXPECT_NEAR(bent.x, expected.x, 1e-7);
    EXPECT_NEAR(bent.z, expected.z, 1e-7);
}

TEST(NormalPerturbation, SlopesAreSampledWithTheScenesNoiseGenerator) {
    // bozo's slope sampled at the four corners of POV-Ray's tetrahedron, 0.02 apart, each height
    // times -5 * bump size; the noise is the scene's generator 3, not the default 2.
    Normal normal;
    normal.pattern = makePattern(PatternKind::Bozo);
    normal.amount = 1.0;
    LookupSettings settings;
    settings.noiseGenerator = 3;
    const glm::dvec3 corners[4] = {{0.942809041, -0.333333333, 0.0},
                                   {-0.471404521, -0.333333333, 0.816496581},
                                   {-0.471404521, -0.333333333, -0.816496581},
                                   {0.0, 1.0, 0.0}};
    const glm::dvec3 at(0.3, 0.45, 0.7);
    glm::dvec3 expected(0, 0, -1);
    for (const glm::dvec3& corner : corners) expected += (patternValue(normal.pattern, at + 0.02 * corner, settings) * -5.0) * corner;
    expected = glm::normalize(expected);
    const glm::dvec3 bent = perturbedNormal(normal, at, {0, 0, -1}, settings);
    EXPECT_NEAR(bent.x, expected.x, 1e-12);
    EXPECT_NEAR(bent.y, expected.y, 1e-12);
    EXPECT_NEAR(bent.z, expected.z, 1e-12);
}

}  // namespace
}  // namespace povtrace
