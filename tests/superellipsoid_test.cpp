// The superellipsoid: hits, misses, normals and inside tests on shapes worked out by hand (<1, 1> is
// the unit sphere, <2, 2> the octahedron |x| + |y| + |z| = 1, <0.5, 1> a rounded box in x and y).

#include "geometry/superellipsoid_hits.h"
#include "tests/shape_test_support.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>

namespace povtrace {
namespace {

const Superellipsoid kSphere{1, 1};
const Superellipsoid kOctahedron{2, 2};

TEST(Superellipsoid, UnitSphereIsHitOnBothSides) {
    const auto hits = sortedHits(kSphere, Ray{{0.6, 0, -5}, {0, 0, 1}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 4.2, 1e-8);
    EXPECT_NEAR(hits[1].distance, 5.8, 1e-8);
    expectDirection(hits[0].normal, {0.6, 0, -0.8}, 1e-6);
    expectDirection(hits[1].normal, {0.6, 0, 0.8}, 1e-6);
}

TEST(Superellipsoid, OctahedronFacesAndNormals) {
    const auto hits = sortedHits(kOctahedron, Ray{{0.25, 0.25, -5}, {0, 0, 1}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 4.5, 1e-8);
    EXPECT_NEAR(hits[1].distance, 5.5, 1e-8);
    expectDirection(hits[0].normal, {1, 1, -1}, 1e-6);
    expectDirection(hits[1].normal, {1, 1, 1}, 1e-6);
}

TEST(Superellipsoid, DistancesAreInTheRaysOwnUnits) {
    // A direction of length 2 (a scaled object) halves the distances.
    const auto hits = sortedHits(kSphere, Ray{{0, 0, -5}, {0, 0, 2}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 2.0, 1e-8);
    EXPECT_NEAR(hits[1].distance, 3.0, 1e-8);
}

TEST(Superellipsoid, RoundedBoxReachesFurtherThanTheSphere) {
    // <0.5, 1>: (x^4 + y^4)^(1/2) + z^2 = 1; along the diagonal x = y at z = 0, x^4 = 1/2.
    const Superellipsoid box{0.5, 1};
    const auto hits = sortedHits(box, Ray{{-3, -3, 0}, {1, 1, 0}});
    ASSERT_EQ(hits.size(), 2u);
    const double x = std::pow(0.5, 0.25);
    EXPECT_NEAR(hits[0].distance, 3 - x, 1e-8);
    EXPECT_NEAR(hits[1].distance, 3 + x, 1e-8);
    expectDirection(hits[0].normal, {-1, -1, 0}, 1e-6);
}

TEST(Superellipsoid, MissesBesideAndBehind) {
    EXPECT_TRUE(sortedHits(kSphere, Ray{{1.5, 0, -5}, {0, 0, 1}}).empty());
    EXPECT_TRUE(sortedHits(kOctahedron, Ray{{0.6, 0.6, -5}, {0, 0, 1}}).empty());
    EXPECT_TRUE(sortedHits(kSphere, Ray{{0, 0, 5}, {0, 0, 1}}).empty());
}

TEST(Superellipsoid, RayFromInsideMeetsTheFarSideOnly) {
    const auto hits = sortedHits(kSphere, Ray{{0, 0, 0}, {1, 0, 0}});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 1.0, 1e-8);
    expectDirection(hits[0].normal, {1, 0, 0}, 1e-6);
}

TEST(Superellipsoid, NormalAtThePoles) {
    expectDirection(superellipsoidNormal(kSphere, {0, 0, 1}), {0, 0, 1}, 1e-6);
    expectDirection(superellipsoidNormal(kSphere, {0, -1, 0}), {0, -1, 0}, 1e-6);
    expectDirection(superellipsoidNormal(kSphere, {-1, 0, 0}), {-1, 0, 0}, 1e-6);
}

TEST(Superellipsoid, InsideTest) {
    EXPECT_TRUE(superellipsoidInside(kSphere, {0, 0, 0}));
    EXPECT_TRUE(superellipsoidInside(kSphere, {0.6, 0.6, 0}));
    EXPECT_FALSE(superellipsoidInside(kOctahedron, {0.6, 0.6, 0}));
    EXPECT_TRUE(superellipsoidInside(kOctahedron, {0.3, 0.3, 0.3}));
    EXPECT_FALSE(superellipsoidInside(kSphere, {0, 0, 1.1}));
}

}  // namespace
}  // namespace povtrace
