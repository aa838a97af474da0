// How far objects may shadow a light projected through a unit sphere at (0, 0, 5), along rays from
// points on the z axis or beside it towards a light further along +z: worked out from the sphere's
// nearest surface, less POV-Ray's 0.001.
#include "render/projected_light.h"

#include <gtest/gtest.h>

namespace povtrace {
namespace {

SceneObject unitSphereAt(const glm::dvec3& center) {
    SceneObject object;
    object.shape = Sphere{center, 1.0};
    return object;
}

TEST(ProjectedLight, ShadowsReachUpToTheProjector) {
    const SceneObject sphere = unitSphereAt({0, 0, 5});
    const std::optional<double> reach = projectedShadowReach(sphere, {{0, 0, 0}, {0, 0, 1}}, 10.0);
    ASSERT_TRUE(reach.has_value());
    EXPECT_NEAR(*reach, 4.0 - 0.001, 1e-12);  // the near side of the sphere is 4 away
}

TEST(ProjectedLight, NoLightWhereTheRayMissesTheProjector) {
    const SceneObject sphere = unitSphereAt({0, 0, 5});
    EXPECT_FALSE(projectedShadowReach(sphere, {{1.5, 0, 0}, {0, 0, 1}}, 10.0).has_value());
}

TEST(ProjectedLight, NoLightWhereTheProjectorLiesBeyondTheLight) {
    const SceneObject sphere = unitSphereAt({0, 0, 5});
    EXPECT_FALSE(projectedShadowReach(sphere, {{0, 0, 0}, {0, 0, 1}}, 3.5).has_value());
    // The light inside the sphere: its near surface still comes first.
    const std::optional<double> inside = projectedShadowReach(sphere, {{0, 0, 0}, {0, 0, 1}}, 4.5);
    ASSERT_TRUE(inside.has_value());
    EXPECT_NEAR(*inside, 3.999, 1e-12);
}

// From a point inside the projector, its far surface is the one the light passes.
TEST(ProjectedLight, FromInsideTheProjector) {
    const SceneObject sphere = unitSphereAt({0, 0, 5});
    const std::optional<double> reach = projectedShadowReach(sphere, {{0, 0, 5}, {0, 0, 1}}, 10.0);
    ASSERT_TRUE(reach.has_value());
    EXPECT_NEAR(*reach, 1.0 - 0.001, 1e-12);
}

}  // namespace
}  // namespace povtrace
