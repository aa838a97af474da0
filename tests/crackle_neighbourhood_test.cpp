// Tests for texture/crackle_neighbourhood.h: the points kept for the last cube are the points of the
// cube asked for, whatever was asked for before.

#include "texture/crackle_neighbourhood.h"
#include "texture/pattern_random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

TEST(CrackleNeighbourhood, OffsetsInPovRayOrder) {
    const auto& offsets = crackleNeighbourOffsets();
    // x = -2 comes first, and with it only y, z in -1..1; 27 + 6 * 9 = 81 cubes in all.
    EXPECT_EQ(offsets.front(), glm::ivec3(-2, -1, -1));
    EXPECT_EQ(offsets[1], glm::ivec3(-2, -1, 0));
    EXPECT_EQ(offsets[9], glm::ivec3(-1, -2, -1));
    EXPECT_EQ(offsets.back(), glm::ivec3(2, 1, 1));
}

TEST(CrackleNeighbourhood, CellPointIsTheCornerPlusThreeTableEntries) {
    const glm::ivec3 cell(3, -7, 12);
    const std::size_t seed = std::size_t(hashCell(3, -7 & 0xfff, 12));
    const glm::dvec3 point = cellPoint(cell);
    EXPECT_EQ(point.x, 3.0 + patternRandom(seed));
    EXPECT_EQ(point.y, -7.0 + patternRandom(seed + 1));
    EXPECT_EQ(point.z, 12.0 + patternRandom(seed + 2));
    EXPECT_EQ(glm::ivec3(std::floor(point.x), std::floor(point.y), std::floor(point.z)), cell);
}

TEST(CrackleNeighbourhood, KeptPointsFollowTheCubeAskedFor) {
    const glm::ivec3 a(0, 0, 0), b(5, -3, 1);
    for (const glm::ivec3& cube : {a, b, b, a, b}) {
        const auto& points = crackleNeighbourhood(cube);
        const auto& offsets = crackleNeighbourOffsets();
        for (std::size_t i = 0; i < kCrackleNeighbours; ++i) ASSERT_EQ(points[i], cellPoint(cube + offsets[i])) << i;
    }
}

}  // namespace
}  // namespace povtrace
