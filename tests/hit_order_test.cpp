// Where POV-Ray's bounding-box queue puts a box for a ray (render/hit_order.h): the entry distance,
// worked out by hand in POV-Ray's single-precision arithmetic.

#include "render/hit_order.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

const BoundingBox kUnitCube{{0, 0, 0}, {1, 1, 1}};

TEST(HitOrder, EntersThroughTheTopFaceOfTheBox) {
    // Straight down from y = 3 through the unit cube: in at y = 1, 2 units along.
    EXPECT_EQ(queueDistance(kUnitCube, Ray{{0.5, 3, 0.5}, {0, -1, 0}}), 2.0);
}

TEST(HitOrder, ReckonsInSinglePrecision) {
    // From y = 3.0000001 the ray enters 2.0000001 along; POV-Ray's single-precision origin is 3 exactly.
    EXPECT_EQ(queueDistance(kUnitCube, Ray{{0.5, 3.0000001, 0.5}, {0, -1, 0}}), 2.0);
}

TEST(HitOrder, ARayBesideTheBoxNeverEntersIt) {
    EXPECT_EQ(queueDistance(kUnitCube, Ray{{2, 3, 0.5}, {0, -1, 0}}), INFINITY);
    // Pointing away: the box lies behind the ray.
    EXPECT_EQ(queueDistance(kUnitCube, Ray{{0.5, 3, 0.5}, {0, 1, 0}}), INFINITY);
}

TEST(HitOrder, UnboundedBoxesComeFirst) {
    const BoundingBox everywhere{glm::dvec3(-kUnboundedExtent), glm::dvec3(kUnboundedExtent)};
    EXPECT_EQ(queueDistance(everywhere, Ray{{0, 0, 0}, {0, 0, 1}}), -INFINITY);
}

}  // namespace
}  // namespace povtrace
