// Normal perturbation against values worked out by hand from POV-Ray 3.7's Perturb_Normal.

#include "texture/normal_perturbation.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace povtrace {
namespace {

TEST(NormalPerturbation, SlopeOfALinearPatternTiltsAgainstItsGradient) {
    // gradient x rises by 1 per unit along x. The tetrahedron of samples `accuracy` apart sees the
    // slope as 4/3 * accuracy * gradient; POV-Ray scales that by -5 * bump size * 0.02 / accuracy.
    Normal normal;
    normal.pattern = makePattern(PatternKind::Gradient);
    normal.pattern.gradient = {1, 0, 0};
    normal.amount = 0.5;
    const glm::dvec3 bent = perturbedNormal(normal, {0.5, 0, 0}, {0, 0, -1}, LookupSettings{});
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.5 * 5.0 * 0.02 * 4.0 / 3.0, 0, -1));
    EXPECT_NEAR(bent.x, expected.x, 1e-7);
    EXPECT_NEAR(bent.y, expected.y, 1e-7);
    EXPECT_NEAR(bent.z, expected.z, 1e-7);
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
    normal.pattern.gradient = {1, 0, 0};
    normal.pattern.warps.warps.push_back(TransformWarp{Transform::scaling({2, 1, 1})});
    const glm::dvec3 bent = perturbedNormal(normal, {1.0, 0, 0}, {0, 0, -1}, LookupSettings{});
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.5 * 5.0 * 0.02 * 4.0 / 3.0 / 2.0, 0, -1));
    EXPECT_NEAR(bent.x, expected.x, 1e-7);
    EXPECT_NEAR(bent.z, expected.z, 1e-7);
}

}  // namespace
}  // namespace povtrace
