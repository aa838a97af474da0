// The photon map: gathering the nearest photons, the adaptive gather and the density estimate,
// with photons placed by hand.

#include "render/photon_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace povtrace {
namespace {

Photon at(double x, double y, double z, double power = 1.0) { return {{x, y, z}, {0, 1, 0}, glm::dvec3(power)}; }

// A row of photons along x at 0, 1, 2, ... 9.
PhotonMap row(const PhotonSettings& settings) {
    PhotonMap map;
    for (int i = 0; i < 10; ++i) map.add(at(double(i), 0, 0));
    map.build(settings);
    return map;
}

PhotonSettings withRadius(double radius) {
    PhotonSettings settings;
    settings.gatherRadius = radius;
    return settings;
}

std::vector<double> xs(const GatheredPhotons& g) {
    std::vector<double> out;
    for (const Photon* p : g.photons) out.push_back(p->position.x);
    std::sort(out.begin(), out.end());
    return out;
}

TEST(PhotonMap, GathersWithinTheRadius) {
    const PhotonMap map = row(withRadius(1.0));
    // Around x = 4.2 within 1.5: the photons at 3, 4 and 5; not enough to fill 100, so the disc
    // keeps its whole radius.
    const GatheredPhotons g = map.gather({4.2, 0, 0}, 1.5, 100);
    EXPECT_EQ(xs(g), (std::vector<double>{3, 4, 5}));
    EXPECT_DOUBLE_EQ(g.radius, 1.5);
}

TEST(PhotonMap, AFullGatherShrinksToItsFarthestPhoton) {
    const PhotonMap map = row(withRadius(1.0));
    // The 2 nearest of 4.2 within 10: 4 (0.2 off) and 5 (0.8 off); the radius is 0.8.
    const GatheredPhotons g = map.gather({4.2, 0, 0}, 10.0, 2);
    EXPECT_EQ(xs(g), (std::vector<double>{4, 5}));
    EXPECT_NEAR(g.radius, 0.8, 1e-12);
}

TEST(PhotonMap, OffTheSurfaceCountsMore) {
    PhotonMap map;
    map.add(at(0.5, 0, 0));  // in the plane y = 0, 0.5 away
    map.add(at(0, 0.5, 0));  // as far, but straight off the plane
    map.build(withRadius(1.0));
    const glm::dvec3 up{0, 1, 0};
    // The second's squared distance 0.25 grows by 16 * |0.5| * 0.25 = 2: out of a radius of 1.
    const GatheredPhotons g = map.gather({0, 0, 0}, 1.0, 100, &up);
    ASSERT_EQ(g.photons.size(), 1u);
    EXPECT_EQ(g.photons[0]->position.x, 0.5);
    EXPECT_EQ(map.gather({0, 0, 0}, 1.0, 100).photons.size(), 2u);
}

TEST(PhotonMap, DensityIsPowerOverTheDisc) {
    const PhotonMap map = row(withRadius(1.0));
    // Three photons of power 1 in a disc of radius 1.5: 3 / (pi 2.25).
    const GatheredPhotons g = map.gather({4.2, 0, 0}, 1.5, 100);
    const glm::dvec3 d = photonDensity(g);
    EXPECT_NEAR(d.r, 3.0 / (M_PI * 2.25), 1e-12);
    EXPECT_EQ(photonDensity(GatheredPhotons{}), glm::dvec3(0.0));
}

TEST(PhotonMap, AdaptiveGatherWidensWhileTooFewAndTheDensityHolds) {
    // First radius 0.6 around x = 4.1 finds the photon at 4 only (density 1 / 0.36); wider by twice
    // that, 1.8: 3, 4 and 5, density 3 / 3.24, lower, so the wider gather is kept; two steps in all.
    PhotonSettings settings = withRadius(0.6);
    settings.gatherMin = 20;
    const PhotonMap map = row(settings);
    const GatheredPhotons g = map.gatherAdaptive({4.1, 0, 0}, {0, 0, 1}, settings);
    EXPECT_EQ(xs(g), (std::vector<double>{3, 4, 5}));
    EXPECT_NEAR(g.radius, 1.8, 1e-12);
}

TEST(PhotonMap, AdaptiveGatherStopsWhenTheDensityJumps) {
    // At x = 0.1 within 0.05 nothing; the density goes from nothing to something, a jump, but with
    // fewer than expand_min photons found the wider gather is taken all the same.
    PhotonSettings settings = withRadius(0.05);
    PhotonMap map = row(settings);
    GatheredPhotons g = map.gatherAdaptive({0.1, 0, 0}, {0, 0, 1}, settings);
    EXPECT_EQ(xs(g), (std::vector<double>{0}));
    // With expand_min 0 the jump wins: the first, empty gather stays.
    settings.expandMin = 0;
    g = map.gatherAdaptive({0.1, 0, 0}, {0, 0, 1}, settings);
    EXPECT_TRUE(g.photons.empty());
}

TEST(PhotonMap, AutomaticRadiusHoldsGatherMaxWhereTheDensityIsAverage) {
    // Two far apart squares of 4 photons 0.1 apart, gather 4: every sample finds its square within
    // the diagonal, 0.1 sqrt 2, so the density is 4 / (pi 0.02) everywhere, and the radius holding 4
    // photons at that density is the diagonal again; no sample lies thinner.
    PhotonMap map;
    for (double x0 : {0.0, 50.0})
        for (double dx : {0.0, 0.1})
            for (double dz : {0.0, 0.1}) map.add(at(x0 + dx, 0, dz));
    PhotonSettings settings;
    settings.gatherMax = 4;
    map.build(settings);
    EXPECT_NEAR(map.gatherRadius(), 0.1 * std::sqrt(2.0), 1e-12);
    // A radius given is taken, times its multiplier.
    settings.gatherRadius = 2.0;
    settings.gatherRadiusMultiplier = 1.5;
    map.build(settings);
    EXPECT_DOUBLE_EQ(map.gatherRadius(), 3.0);
}

}  // namespace
}  // namespace povtrace
