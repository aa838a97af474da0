// The normals of ripples, waves and quilted (texture/pattern_bumps.h), worked out by hand from POV-Ray
// 3.7's formulas, and that a normal { } of them uses those instead of the pattern's slope.

#include "texture/normal_perturbation.h"
#include "texture/pattern_bumps.h"
#include "texture/waveforms.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace povtrace {
namespace {

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = 1e-12) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// One source at the origin, of the given frequency.
WaveSources sourceAtOrigin(double frequency) {
    WaveSources sources;
    sources.position = {glm::dvec3(0.0)};
    sources.frequency = {frequency};
    return sources;
}

TEST(PatternBumps, RipplesPushAwayFromTheSourceByTheWave) {
    // 1.25 from the source the wave is at its crest, sin(2 pi 1.25) = 1: a push of the bump size
    // along the unit direction from the source; a trough, 0.75 away, pulls back.
    const Pattern ripples = makePattern(PatternKind::Ripples);
    const WaveSources one = sourceAtOrigin(1.0);
    expectNear(ripplesBump(ripples, 0.8, {1.25, 0, 0}, one), {0.8, 0, 0});
    expectNear(ripplesBump(ripples, 0.8, {0, -0.75, 0}, one), {0, 0.8, 0});
}

TEST(PatternBumps, RipplesAverageOverTheSources) {
    // Two sources, at +x and -x: at the origin each is 1 away, at phase 0 of its wave, pushing 0;
    // with phase 0.25 each pushes 1/2 away from itself, and the two cancel.
    Pattern ripples = makePattern(PatternKind::Ripples);
    ripples.phase = 0.25;
    WaveSources two;
    two.position = {{1, 0, 0}, {-1, 0, 0}};
    two.frequency = {1, 1};
    expectNear(ripplesBump(ripples, 1.0, {0, 0, 0}, two), {0, 0, 0});
    // At (0, 1, 0) each is sqrt(2) away; both push along +y by 1/2 * (1/sqrt 2) * wave.
    const double wave = std::sin(kTwoPi * (std::sqrt(2.0) + 0.25));
    expectNear(ripplesBump(ripples, 1.0, {0, 1, 0}, two), {0, wave / std::sqrt(2.0), 0}, 1e-9);
}

TEST(PatternBumps, WavesPushByTheWaveOverItsFrequency) {
    // Frequency 0.5: 0.5 from the source the wave is at 0.25 of its cycle, its crest; the push is the
    // bump size over the frequency.
    const Pattern waves = makePattern(PatternKind::Waves);
    expectNear(wavesBump(waves, 0.4, {0, 0, 0.5}, sourceAtOrigin(0.5)), {0, 0, 0.8});
}

TEST(PatternBumps, QuiltedPushesAlongTheOffsetFromTheCubesCentre) {
    // (0.75, 0.5, 0.5) is 0.25 from its cube's centre along x. With both controls 1 the curve is
    // t^3 + 3t(1-t) = 0.578125 at t = 0.25, times 1/sqrt(3/4).
    const Pattern quilted = makePattern(PatternKind::Quilted);
    const double curve = 0.578125 * 1.154700538;
    expectNear(quiltedBump(quilted, 2.0, {0.75, 0.5, 0.5}), {2.0 * curve * 0.25, 0, 0});
    // Below zero the cubes are POV-Ray's FLOOR's: -1.25 lies in the cube from -2, 0.25 past its centre.
    expectNear(quiltedBump(quilted, 2.0, {-1.25, 0.5, 0.5}), {2.0 * curve * 0.25, 0, 0});
}

TEST(PatternBumps, ANormalOfQuiltedUsesItsOwnFormula) {
    Normal normal;
    normal.pattern = makePattern(PatternKind::Quilted);
    normal.amount = 2.0;
    const glm::dvec3 bent = perturbedNormal(normal, {0.75, 0.5, 0.5}, {0, 0, -1}, LookupSettings{});
    const double push = 2.0 * 0.578125 * 1.154700538 * 0.25;
    expectNear(bent, glm::normalize(glm::dvec3(push, 0, -1)));
}

TEST(PatternBumps, ANormalOfRipplesUsesTheScenesSources) {
    Normal normal;
    normal.pattern = makePattern(PatternKind::Ripples);
    normal.amount = 0.8;
    const WaveSources one = sourceAtOrigin(1.0);
    LookupSettings settings;
    settings.waves = &one;
    const glm::dvec3 bent = perturbedNormal(normal, {1.25, 0, 0}, {0, 0, -1}, settings);
    expectNear(bent, glm::normalize(glm::dvec3(0.8, 0, -1)));
}

}  // namespace
}  // namespace povtrace
