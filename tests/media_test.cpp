// Participating media (render/media.h) against values worked out by hand from POV-Ray 3.7's
// sampling: method 3 with max(2, samples / 2 + 1) sub-intervals whose ends lie 1 / (parts + 1)
// apart, each one's light dimmed by the optical depth of those before it.

#include "render/media.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace povtrace {
namespace {

const Ray kAlongZ{{0, 0, 0}, {0, 0, 1}};

double never() { return 0.5; }

MediaEffect integrate(const Media& media, double depth, bool shadowRay = false,
                      const std::vector<LightSource>& lights = {}, const LightReaching& reaching = {}) {
    const std::function<double()> random = never;
    return integrateMedia({&media}, {kAlongZ, depth, shadowRay}, lights, reaching, LookupSettings{}, random);
}

TEST(MediaPhase, TypesAsPovRayNormalisesThem) {
    Scattering s;
    s.type = 1;
    EXPECT_DOUBLE_EQ(scatteringPhase(s, 0.3), 1.0);
    s.type = 4;  // Rayleigh: 0.799372013 (1 + cos^2)
    EXPECT_NEAR(scatteringPhase(s, 0.0), 0.799372013, 1e-12);
    EXPECT_NEAR(scatteringPhase(s, -1.0), 2.0 * 0.799372013, 1e-12);
    s.type = 2;  // Mie hazy at cos 1: 0.576655375 (1 + 9)
    EXPECT_NEAR(scatteringPhase(s, 1.0), 5.76655375, 1e-9);
    s.type = 3;  // Mie murky at cos -1: only the constant term
    EXPECT_NEAR(scatteringPhase(s, -1.0), 0.495714547, 1e-12);
    s.type = 5;  // Henyey-Greenstein, g 0.5, forward: 0.75 / 0.25^1.5 = 6
    s.eccentricity = 0.5;
    EXPECT_NEAR(scatteringPhase(s, 1.0), 6.0, 1e-12);
    s.eccentricity = 0.0;
    EXPECT_NEAR(scatteringPhase(s, 0.7), 1.0, 1e-12);
}

TEST(Media, ConstantEmissionAddsItsLengthWorth) {
    Media media;
    media.emission = {0.2, 0.4, 0.0};
    const MediaEffect effect = integrate(media, 3.0);
    EXPECT_NEAR(effect.emitted.r, 0.6, 1e-12);
    EXPECT_NEAR(effect.emitted.g, 1.2, 1e-12);
    EXPECT_EQ(effect.transmittance, glm::dvec3(1.0));
}

TEST(Media, AbsorptionDimsByItsOpticalDepth) {
    Media media;
    media.absorption = glm::dvec3(0.5);
    EXPECT_NEAR(integrate(media, 2.0).transmittance.g, std::exp(-1.0), 1e-12);
    // A shadow ray through plain media takes one sample: the same depth.
    EXPECT_NEAR(integrate(media, 2.0, true).transmittance.g, std::exp(-1.0), 1e-12);
}

TEST(Media, SubIntervalsDimEachOtherInOrder) {
    // samples 1: two sub-intervals; the second's light is dimmed by the first's optical depth
    // (a L = 2) over half the interval: e L (1 + e^-1) / 2.
    Media media;
    media.minimumSamples = media.maximumSamples = 1;
    media.emission = glm::dvec3(0.5);
    media.absorption = glm::dvec3(2.0);
    const MediaEffect effect = integrate(media, 1.0);
    EXPECT_NEAR(effect.emitted.r, 0.5 * (1.0 + std::exp(-1.0)) / 2.0, 1e-12);
    // samples 10: six sub-intervals, the j-th dimmed by e^(-2 j / 6).
    media.minimumSamples = media.maximumSamples = 10;
    double expected = 0.0;
    for (int j = 0; j < 6; ++j) expected += 0.5 * std::exp(-2.0 * j / 6.0) / 6.0;
    EXPECT_NEAR(integrate(media, 1.0).emitted.r, expected, 1e-12);
}

TEST(Media, DensitySamplesStopShortOfTheIntervalsEnd) {
    // A density of 1 from z = 0.7 on: the samples of method 3 (samples 1, aa_level 1) lie at
    // 0, 1/6, 1/3, 1/2 and 2/3 of the way, so none sees it.
    Media media;
    media.minimumSamples = media.maximumSamples = 1;
    media.aaLevel = 1;
    media.emission = glm::dvec3(1.0);
    Pigment density;
    density.pattern = makePattern(PatternKind::Gradient);
    density.pattern.parameters.edit().gradient = {0, 0, 1};
    density.map = ColorMap{{{0.0, Color{glm::dvec3(0.0)}}, {0.699, Color{glm::dvec3(0.0)}}, {0.701, Color{glm::dvec3(1.0)}},
                            {1.0, Color{glm::dvec3(1.0)}}}};
    media.densities.push_back(density);
    EXPECT_NEAR(integrate(media, 0.99).emitted.r, 0.0, 1e-12);
}

TEST(Media, DensityMapPicksDensitiesAsAPigmentMapPicksPigments) {
    // gradient x over a density_map: density 0.2 below x = 0.5, 0.8 from there; a ray along z at
    // x = 0.25 then x = 0.75 sees a constant density along its way (4 units of emission 0.5).
    Media media;
    media.emission = glm::dvec3(0.5);
    Pigment density;
    density.pattern = makePattern(PatternKind::Gradient);
    density.pattern.parameters.edit().gradient = {1, 0, 0};
    auto plain = [](double d) {
        auto p = std::make_shared<Pigment>();
        p->color = Color{glm::dvec3(d)};
        return std::shared_ptr<const Pigment>(p);
    };
    density.map = DensityMap{{{0.5, plain(0.2)}, {0.5, plain(0.8)}}};
    media.densities.push_back(density);
    const std::function<double()> random = never;
    const auto emitted = [&](double x) {
        return integrateMedia({&media}, {{{x, 0, 0}, {0, 0, 1}}, 4.0, false}, {}, {}, LookupSettings{}, random).emitted.r;
    };
    EXPECT_NEAR(emitted(0.25), 0.2 * 0.5 * 4.0, 1e-12);
    EXPECT_NEAR(emitted(0.75), 0.8 * 0.5 * 4.0, 1e-12);
}

TEST(Media, ShadowRaysWithoutExtinctionPassUntouched) {
    Media media;
    media.emission = glm::dvec3(1.0);
    const MediaEffect effect = integrate(media, 5.0, true);
    EXPECT_EQ(effect.transmittance, glm::dvec3(1.0));
    EXPECT_EQ(effect.emitted, glm::dvec3(0.0));
}

TEST(Media, ScatteringGathersTheLightReachingEachSample) {
    Media media;
    media.hasScattering = true;
    media.scattering.color = glm::dvec3(0.1);
    media.scattering.extinction = 0.0;  // no dimming: the sum is the scattered light times the length
    LightSource light;
    light.position = {0, 10, 0};
    int asked = 0;
    const LightReaching reaching = [&](std::size_t, const glm::dvec3&, glm::dvec3& color, glm::dvec3& towards) {
        ++asked;
        color = glm::dvec3(2.0);
        towards = {0, 1, 0};
        return true;
    };
    const MediaEffect effect = integrate(media, 4.0, false, {light}, reaching);
    EXPECT_NEAR(effect.emitted.b, 0.1 * 2.0 * 4.0, 1e-12);
    EXPECT_GT(asked, 0);
    // A shadowless light lights no medium.
    light.shadowless = true;
    asked = 0;
    EXPECT_EQ(integrate(media, 4.0, false, {light}, reaching).emitted, glm::dvec3(0.0));
    EXPECT_EQ(asked, 0);
}

TEST(MediaLightInterval, SpotlightConeAcrossTheRay) {
    // A cone of 45 degrees down from the origin, crossed one unit below by a ray along x from
    // x = -5: inside for |x| <= 1, so from 4 to 6.
    LightSource spot;
    spot.kind = LightKind::Spotlight;
    spot.position = {0, 0, 0};
    spot.pointAt = {0, -1, 0};
    spot.falloff = 45.0;
    double from = 0.0, to = 0.0;
    ASSERT_TRUE(spotlightInterval(spot, {{-5, -1, 0}, {1, 0, 0}}, from, to));
    EXPECT_NEAR(from, 4.0, 1e-9);
    EXPECT_NEAR(to, 6.0, 1e-9);
    // Above the light, going away from it: no part lit.
    EXPECT_FALSE(spotlightInterval(spot, {{-5, 1, 0}, {0, 1, 0}}, from, to));
}

TEST(MediaLightInterval, CylinderBeamAcrossTheRay) {
    LightSource beam;
    beam.kind = LightKind::Cylinder;
    beam.position = {0, 10, 0};
    beam.pointAt = {0, 0, 0};
    beam.falloff = 2.0;  // the beam's radius
    double from = 0.0, to = 0.0;
    ASSERT_TRUE(cylinderLightInterval(beam, {{-5, 0, 0}, {1, 0, 0}}, from, to));
    EXPECT_NEAR(from, 3.0, 1e-9);
    EXPECT_NEAR(to, 7.0, 1e-9);
}

}  // namespace
}  // namespace povtrace
