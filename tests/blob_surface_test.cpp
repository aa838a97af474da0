// blob: hits, normals and inside tests of sphere, cylinder and stretched components, negative
// strengths, and POV-Ray's bounding box. Expected values are worked out by hand: a component of
// strength s and radius R has the field s (1 - d^2 / R^2)^2, so one alone of strength 1 reaches the
// threshold T at d = R sqrt(1 - sqrt(T)).

#include "geometry/blob_surface.h"
#include "geometry/bounds.h"
#include "geometry/intersect.h"
#include "tests/shape_test_support.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

namespace povtrace {
namespace {

BlobComponent sphere(glm::dvec3 center, double radius, double strength, Transform transform = {}) {
    BlobComponent c;
    c.center = center;
    c.radius = radius;
    c.strength = strength;
    c.transform = transform;
    return c;
}

BlobComponent cylinder(glm::dvec3 a, glm::dvec3 b, double radius, double strength) {
    BlobComponent c = sphere(a, radius, strength);
    c.kind = BlobComponent::Kind::Cylinder;
    c.end = b;
    return c;
}

SceneObject blobOf(double threshold, std::vector<BlobComponent> components) {
    Blob blob;
    blob.threshold = threshold;
    blob.components = std::move(components);
    blob.field = std::make_shared<const BlobField>(blobField(blob));
    SceneObject o;
    o.shape = blob;
    return o;
}

// Where one component of strength 1 and radius 1 reaches threshold 0.5.
const double kReach = std::sqrt(1 - std::sqrt(0.5));

TEST(BlobSurface, SingleSphere) {
    const SceneObject blob = blobOf(0.5, {sphere({0, 0, 0}, 1, 1)});
    const auto d = hitDistances(blob, Ray{{0, 0, -5}, {0, 0, 1}});
    ASSERT_EQ(d.size(), 2u);
    EXPECT_NEAR(d[0], 5 - kReach, 1e-9);
    EXPECT_NEAR(d[1], 5 + kReach, 1e-9);
    const auto hit = nearestHit(blob, Ray{{0, 0, -5}, {0, 0, 1}}, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    expectDirection(hit->normal, {0, 0, -1});
    // A direction of length 2 halves the distances.
    EXPECT_NEAR(hitDistances(blob, Ray{{0, 0, -5}, {0, 0, 2}})[0], (5 - kReach) / 2, 1e-9);
    EXPECT_TRUE(hitDistances(blob, Ray{{0, 0.6, -5}, {0, 0, 1}}).empty());
    EXPECT_TRUE(inside(blob, {0, 0, 0}));
    EXPECT_TRUE(inside(blob, {0.5, 0, 0}));
    EXPECT_FALSE(inside(blob, {0.6, 0, 0}));
}

TEST(BlobSurface, TwoSpheresMerge) {
    // Beyond x = -0.5 only the left sphere reaches: (1 - (x + 0.5)^2)^2 = 0.6.
    const SceneObject blob = blobOf(0.6, {sphere({-0.5, 0, 0}, 1, 1), sphere({0.5, 0, 0}, 1, 1)});
    const double edge = 0.5 + std::sqrt(1 - std::sqrt(0.6));
    const auto d = hitDistances(blob, Ray{{-5, 0, 0}, {1, 0, 0}});
    ASSERT_EQ(d.size(), 2u);
    EXPECT_NEAR(d[0], 5 - edge, 1e-9);
    EXPECT_NEAR(d[1], 5 + edge, 1e-9);
    // Between the centres the two fields add up: 2 (1 - 0.25)^2 = 1.125 at the origin.
    EXPECT_TRUE(inside(blob, {0, 0, 0}));
}

TEST(BlobSurface, NegativeStrengthSubtracts) {
    // 2 - 1 of the same reach leaves the single sphere's field.
    const SceneObject blob = blobOf(0.5, {sphere({0, 0, 0}, 1, 2), sphere({0, 0, 0}, 1, -1)});
    const auto d = hitDistances(blob, Ray{{0, 0, -5}, {0, 0, 1}});
    ASSERT_EQ(d.size(), 2u);
    EXPECT_NEAR(d[0], 5 - kReach, 1e-9);
    // A negative component alone has no surface.
    EXPECT_TRUE(hitDistances(blobOf(0.5, {sphere({0, 0, 0}, 1, -1)}), Ray{{0, 0, -5}, {0, 0, 1}}).empty());
}

TEST(BlobSurface, CylinderAndItsRoundedEnds) {
    const SceneObject blob = blobOf(0.5, {cylinder({-1, 0, 0}, {1, 0, 0}, 1, 1)});
    // Across the middle: the distance from the axis sets the field.
    const auto side = nearestHit(blob, Ray{{0.3, -5, 0}, {0, 1, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(side);
    EXPECT_NEAR(side->distance, 5 - kReach, 1e-9);
    expectDirection(side->normal, {0, -1, 0});
    // Along the axis: the hemisphere about the end (-1, 0, 0).
    const auto end = nearestHit(blob, Ray{{-5, 0, 0}, {1, 0, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(end);
    EXPECT_NEAR(end->distance, 4 - kReach, 1e-9);
    expectDirection(end->normal, {-1, 0, 0});
    EXPECT_EQ(hitDistances(blob, Ray{{-5, 0, 0}, {1, 0, 0}}).size(), 2u);
    EXPECT_TRUE(inside(blob, {1.2, 0, 0}));
    EXPECT_FALSE(inside(blob, {1.6, 0, 0}));
}

TEST(BlobSurface, StretchedComponentIsAnEllipsoid) {
    const SceneObject blob = blobOf(0.5, {sphere({0, 0, 0}, 1, 1, Transform::scaling({1, 2, 1}))});
    const auto top = nearestHit(blob, Ray{{0, 5, 0}, {0, -1, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(top);
    EXPECT_NEAR(top->distance, 5 - 2 * kReach, 1e-9);
    expectDirection(top->normal, {0, 1, 0});
    const auto side = nearestHit(blob, Ray{{5, 0, 0}, {-1, 0, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(side);
    EXPECT_NEAR(side->distance, 5 - kReach, 1e-9);
    EXPECT_TRUE(inside(blob, {0, 1, 0}));
    EXPECT_FALSE(inside(blob, {0.6, 0, 0}));
}

TEST(BlobSurface, InsideToleranceIsAMillionth) {
    // The field at the origin is exactly the strength: 0.5 against threshold 0.5 + 1e-7 is inside.
    EXPECT_TRUE(inside(blobOf(0.5 + 1e-7, {sphere({0, 0, 0}, 1, 0.5)}), {0, 0, 0}));
    EXPECT_FALSE(inside(blobOf(0.5 + 1e-5, {sphere({0, 0, 0}, 1, 0.5)}), {0, 0, 0}));
}

TEST(BlobSurface, BoxAroundThePositiveComponents) {
    // As POV-Ray 3.7: min_extent/max_extent of blob { threshold 0.5 sphere { <1,0,0>, 2, 1 }
    // cylinder { 0, <3,1,0>, 1, 1 } sphere { <0,5,0>, 1, -2 } }: the turned cylinder's spheres are
    // inflated, the negative sphere left out.
    const SceneObject blob = blobOf(0.5, {sphere({1, 0, 0}, 2, 1), cylinder({0, 0, 0}, {3, 1, 0}, 1, 1),
                                          sphere({0, 5, 0}, 1, -2)});
    const BoundingBox box = bounds(blob);
    const glm::dvec3 lo(-1.5162, -2.3366, -2.8366), hi(4.5162, 3.3366, 2.8366);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(box.minimum[i], lo[i], 1e-4);
        EXPECT_NEAR(box.maximum[i], hi[i], 1e-4);
    }
}

TEST(BlobSurface, TurnedAndEvenlyScaledSphereStaysASphere) {
    // POV-Ray 3.7: sphere { <1,0,0>, 2, 1 rotate 30*z scale 2 translate y } keeps a tight box:
    // centre (2 cos 30, 2 sin 30 + 1, 0) = (1.7321, 2, 0), radius 4.
    const Transform moved = Transform::rotation({0, 0, 30}).then(Transform::scaling(glm::dvec3(2))).then(
        Transform::translation({0, 1, 0}));
    const SceneObject blob = blobOf(0.5, {sphere({1, 0, 0}, 2, 1, moved)});
    const BoundingBox box = bounds(blob);
    expectDirection(box.maximum - box.minimum, {8, 8, 8});
    EXPECT_NEAR(box.minimum.x, -2.2679, 1e-4);
    EXPECT_NEAR(box.maximum.y, 6, 1e-6);
    // Its surface is the sphere's, radius 4 kReach about the moved centre.
    const auto hit = nearestHit(blob, Ray{{std::sqrt(3.0), 2, -10}, {0, 0, 1}}, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 10 - 4 * kReach, 1e-9);
}

}  // namespace
}  // namespace povtrace
