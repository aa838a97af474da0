// The ovus with radii 1 and 0.5: its tube has radius 2, centre 0.992157 across the axis at
// y = -0.125, touching the bottom sphere at y = 0.125 and the top one at y = 1.375 (worked out from
// h^2 + v^2 = 1 and h^2 + (v - 1)^2 = 1.5^2).

#include "geometry/ovus_hits.h"
#include "scene/scene.h"
#include "tests/shape_test_support.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace povtrace {
namespace {

const Ovus kEgg{1.0, 0.5};

TEST(Ovus, LayoutTouchesBothSpheres) {
    const OvusLayout layout = ovusLayout(kEgg);
    EXPECT_DOUBLE_EQ(layout.tubeRadius, 2.0);
    EXPECT_NEAR(layout.tubeCenterY, -0.125, 1e-12);
    EXPECT_NEAR(layout.tubeCenterOut, std::sqrt(0.984375), 1e-12);
    EXPECT_NEAR(layout.bottomSeamY, 0.125, 1e-12);
    EXPECT_NEAR(layout.topSeamY, 1.375, 1e-12);
}

TEST(Ovus, AlongTheAxisTheSpheresShow) {
    const auto hits = sortedHits(kEgg, Ray{{0, 5, 0}, {0, -1, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 3.5, 1e-9);
    expectDirection(hits[0].normal, {0, 1, 0}, 1e-6);
    EXPECT_NEAR(hits[1].distance, 6.0, 1e-9);
    expectDirection(hits[1].normal, {0, -1, 0}, 1e-6);
    // Distances are in units of the direction.
    const auto scaled = sortedHits(kEgg, Ray{{0, 5, 0}, {0, -2, 0}});
    ASSERT_EQ(scaled.size(), 2u);
    EXPECT_NEAR(scaled[0].distance, 1.75, 1e-9);
    EXPECT_NEAR(scaled[1].distance, 3.0, 1e-9);
}

TEST(Ovus, BetweenTheSeamsTheTubeShows) {
    // At y = 0.5 the tube is |x| = sqrt(4 - 0.625^2) - 0.992157 = 0.907678 from the axis.
    const double half = std::sqrt(4 - 0.625 * 0.625) - std::sqrt(0.984375);
    const auto hits = sortedHits(kEgg, Ray{{-5, 0.5, 0}, {1, 0, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 5 - half, 1e-7);
    EXPECT_NEAR(hits[1].distance, 5 + half, 1e-7);
    // The normal points from the circle's centre on the far side of the axis.
    expectDirection(hits[0].normal, {-(half + std::sqrt(0.984375)), 0.625, 0}, 1e-6);
    expectDirection(hits[1].normal, {half + std::sqrt(0.984375), 0.625, 0}, 1e-6);
    EXPECT_TRUE(sortedHits(kEgg, Ray{{-5, 3, 0}, {1, 0, 0}}).empty());
    EXPECT_TRUE(sortedHits(kEgg, Ray{{-5, 0.5, 0}, {-1, 0, 0}}).empty());
}

TEST(Ovus, InsideIsEitherSphereOrTheLemon) {
    EXPECT_TRUE(ovusInside(kEgg, {0, 0, 0}));
    EXPECT_TRUE(ovusInside(kEgg, {0, 1.4, 0}));
    // At y = 0.3 the tube is 0.962165 from the axis, the bottom sphere 0.953939.
    EXPECT_TRUE(ovusInside(kEgg, {0.96, 0.3, 0}));
    EXPECT_FALSE(ovusInside(kEgg, {0.97, 0.3, 0}));
    EXPECT_FALSE(ovusInside(kEgg, {0, 1.6, 0}));
    EXPECT_FALSE(ovusInside(kEgg, {0, -1.1, 0}));
    const Shape shape = kEgg;
    EXPECT_TRUE(hasSurface(shape));
    EXPECT_TRUE(shapeInside(shape, {0.96, 0.3, 0}));
}

}  // namespace
}  // namespace povtrace
