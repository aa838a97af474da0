// The sphere sweep: a linear sweep of equal spheres is a capsule; one of growing radii a capped
// cone; a bent linear sweep shows the joint sphere merged in; the splines' segments follow their
// bases, and the envelope of a b_spline of equal spheres along a line is a cylinder again.

#include "geometry/sphere_sweep_hits.h"
#include "scene/scene.h"
#include "tests/shape_test_support.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace povtrace {
namespace {

SphereSweep sweepOf(SweepKind kind, std::vector<SphereSweep::Sphere> spheres) {
    SphereSweep sweep;
    sweep.kind = kind;
    sweep.spheres = std::move(spheres);
    return sweep;
}

const SphereSweep kCapsule = sweepOf(SweepKind::Linear, {{{0, 0, 0}, 1}, {{4, 0, 0}, 1}});

TEST(SphereSweep, LinearCapsuleSideAndEnds) {
    // Across the middle: the cylinder of radius 1.
    auto hits = sortedHits(kCapsule, Ray{{2, 5, 0}, {0, -1, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 4.0, 1e-9);
    EXPECT_NEAR(hits[1].distance, 6.0, 1e-9);
    expectDirection(hits[0].normal, {0, 1, 0}, 1e-6);
    expectDirection(hits[1].normal, {0, -1, 0}, 1e-6);
    // Along the axis: only the outer ends of the two spheres, the closing discs and the inner halves
    // merged away.
    hits = sortedHits(kCapsule, Ray{{-5, 0, 0}, {1, 0, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 4.0, 1e-9);
    EXPECT_NEAR(hits[1].distance, 10.0, 1e-9);
    expectDirection(hits[0].normal, {-1, 0, 0}, 1e-6);
    expectDirection(hits[1].normal, {1, 0, 0}, 1e-6);
    // Over an end cap at x = -0.6: the sphere, 0.8 high.
    hits = sortedHits(kCapsule, Ray{{-0.6, 5, 0}, {0, -1, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 4.2, 1e-9);
    EXPECT_TRUE(sortedHits(kCapsule, Ray{{2, 5, 1.1}, {0, -1, 0}}).empty());
    // Units of the direction.
    EXPECT_NEAR(sortedHits(kCapsule, Ray{{2, 5, 0}, {0, -2, 0}})[0].distance, 2.0, 1e-9);
}

TEST(SphereSweep, GrowingRadiiMakeATangentCone) {
    // Radii 1 to 2 over a length of 4: the envelope's half angle a has sin a = 1/4, and at the middle
    // (x = 2, sphere radius 1.5) it stands 1.5 / cos a above the axis.
    const SphereSweep cone = sweepOf(SweepKind::Linear, {{{0, 0, 0}, 1}, {{4, 0, 0}, 2}});
    const auto hits = sortedHits(cone, Ray{{2, 5, 0}, {0, -1, 0}});
    ASSERT_EQ(hits.size(), 2u);
    const double cosA = std::sqrt(1 - 1.0 / 16);
    EXPECT_NEAR(hits[0].distance, 5 - 1.5 / cosA, 1e-9);
    expectDirection(hits[0].normal, {-0.25, cosA, 0}, 1e-6);
}

TEST(SphereSweep, BentLinearSweepMergesTheJoint) {
    const SphereSweep bent = sweepOf(SweepKind::Linear, {{{-3, 0, 0}, 1}, {{0, 0, 0}, 1}, {{0, 3, 0}, 1}});
    // Up at x = 0.6, past the joint's outer corner: in at the joint sphere's bottom (y = -0.8), then
    // inside the upright all the way to its end sphere's top (y = 3.8); the parts' inner crossings
    // are merged away.
    const auto hits = sortedHits(bent, Ray{{0.6, -5, 0}, {0, 1, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 4.2, 1e-9);
    EXPECT_NEAR(hits[1].distance, 8.8, 1e-9);  // the top of the upright's end sphere, at y = 3.8
}

TEST(SphereSweep, SplineSegmentsFollowTheirBases) {
    const std::vector<SphereSweep::Sphere> spheres{{{0, 0, 0}, 1}, {{1, 0, 0}, 1}, {{2, 0, 0}, 1}, {{3, 0, 0}, 1}};
    const auto cubic = sweepSegments(sweepOf(SweepKind::CubicSpline, spheres));
    ASSERT_EQ(cubic.size(), 1u);
    // Catmull-Rom runs from the second point to the third.
    EXPECT_NEAR(cubic[0].center[0].x, 1.0, 1e-12);
    EXPECT_NEAR(cubic[0].center[0].x + cubic[0].center[1].x + cubic[0].center[2].x + cubic[0].center[3].x, 2.0, 1e-12);
    const auto bspline = sweepSegments(sweepOf(SweepKind::BSpline, spheres));
    ASSERT_EQ(bspline.size(), 1u);
    // The uniform b_spline starts at (P0 + 4 P1 + P2) / 6 = 1.
    EXPECT_NEAR(bspline[0].center[0].x, 1.0, 1e-12);
    EXPECT_NEAR(bspline[0].radius[0], 1.0, 1e-12);
    // Equal spheres along a line: a cylinder of radius 1 between x = 1 and 2.
    const auto hits = sortedHits(sweepOf(SweepKind::BSpline, spheres), Ray{{1.5, 5, 0}, {0, -1, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 4.0, 1e-6);
    EXPECT_NEAR(hits[1].distance, 6.0, 1e-6);
    expectDirection(hits[0].normal, {0, 1, 0}, 1e-6);
}

TEST(SphereSweep, InsideIsOnSomeSphereOfTheSweep) {
    EXPECT_TRUE(sphereSweepInside(kCapsule, {2, 0.5, 0}));
    EXPECT_TRUE(sphereSweepInside(kCapsule, {-0.5, 0, 0}));
    EXPECT_FALSE(sphereSweepInside(kCapsule, {2, 1.5, 0}));
    EXPECT_FALSE(sphereSweepInside(kCapsule, {5.5, 0, 0}));
    const Shape shape = kCapsule;
    EXPECT_TRUE(hasSurface(shape));
    EXPECT_TRUE(shapeInside(shape, {2, 0.5, 0}));
}

}  // namespace
}  // namespace povtrace
