// interior { caustics F }: the gain a layer gives the light it lets through, worked out by hand from
// POV-Ray 3.7's 1 + |N.D|^(45 F).

#include "render/fake_caustics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

TEST(FakeCaustics, HeadOnDoublesTheLight) {
    EXPECT_DOUBLE_EQ(fakeCausticsGain(1.0, {0, 1, 0}, {0, 1, 0}), 2.0);
    // The side the ray crosses from does not matter.
    EXPECT_DOUBLE_EQ(fakeCausticsGain(1.0, {0, 1, 0}, {0, -1, 0}), 2.0);
}

TEST(FakeCaustics, GrazingLeavesTheLight) {
    EXPECT_DOUBLE_EQ(fakeCausticsGain(1.0, {0, 1, 0}, {1, 0, 0}), 1.0);
}

TEST(FakeCaustics, TheExponentIsFortyFiveTimesTheValue) {
    // 60 degrees off the normal: cos 1/2, so caustics 0.2 gives 1 + 0.5^9 = 1 + 1/512.
    const glm::dvec3 direction{std::sqrt(3.0) / 2.0, 0.5, 0.0};
    EXPECT_NEAR(fakeCausticsGain(0.2, {0, 1, 0}, direction), 1.0 + 1.0 / 512.0, 1e-12);
    // caustics 1 at cos 0.99: 1 + 0.99^45 = 1.63619...
    const glm::dvec3 nearNormal{std::sqrt(1.0 - 0.99 * 0.99), 0.99, 0.0};
    EXPECT_NEAR(fakeCausticsGain(1.0, {0, 1, 0}, nearNormal), 1.0 + std::pow(0.99, 45.0), 1e-12);
    EXPECT_NEAR(fakeCausticsGain(1.0, {0, 1, 0}, nearNormal), 1.636185, 1e-6);
}

TEST(FakeCaustics, ZeroChangesNothing) {
    EXPECT_DOUBLE_EQ(fakeCausticsGain(0.0, {0, 1, 0}, {0, 1, 0}), 1.0);
}

}  // namespace
}  // namespace povtrace
