// height_field against values worked out by hand on a 3x3 grid (2x2 cells of half a unit each).

#include "geometry/height_field_hits.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {
namespace {

// Heights as 16-bit steps over 65536 per unit, as POV-Ray stores them.
HeightField fieldOf(std::initializer_list<int> steps, bool smooth = false, double waterLevel = 0.0) {
    auto grid = std::make_shared<HeightGrid>();
    grid->columns = 3, grid->rows = 3;
    for (const int s : steps) grid->heights.push_back(std::uint16_t(s));
    HeightField field;
    field.grid = grid;
    field.smooth = smooth;
    field.waterLevel = waterLevel;
    return field;
}

// Row 0 (z = 0) first. The cell at x, z in [0, 0.5] rises along x on its lower triangle only:
// grid point (1, 0) is at 32768 steps (height 0.5), everything else at 16384 (0.25).
HeightField ramp(bool smooth = false) {
    return fieldOf({16384, 32768, 16384, 16384, 16384, 16384, 16384, 16384, 16384}, smooth);
}

std::vector<LocalHit> hitsOf(const HeightField& f, const Ray& ray) {
    std::vector<LocalHit> hits;
    heightFieldHits(f, ray, 1e-9, INFINITY, hits);
    return hits;
}

const glm::dvec3 kDown{0, -1, 0};

TEST(HeightField, LowerTriangleOfACell) {
    // At (0.25, 0.1) in the first cell: s = 0.5, t = 0.2 in cell units, below the diagonal. The lower
    // triangle's plane: 0.25 + 0.25 * s over the cell (0.25 at s = 0, 0.5 at s = 1): 0.375.
    const auto hits = hitsOf(ramp(), {{0.25, 2, 0.1}, kDown});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 2 - 0.375, 1e-9);
    // Its normal in grid units is (-16384, 1, 0); in the unit square's, times (2, 65536, 2).
    const glm::dvec3 n = glm::normalize(hits[0].normal);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-32768, 65536, 0));
    EXPECT_NEAR(n.x, expected.x, 1e-12);
    EXPECT_NEAR(n.y, expected.y, 1e-12);
    EXPECT_NEAR(n.z, 0.0, 1e-12);
}

TEST(HeightField, UpperTriangleOfACellSlopesAlongZ) {
    // At (0.4, 0.4): s = t = 0.8, above the diagonal; corners (1,0), (0,1), (1,1) are at 0.5, 0.25,
    // 0.25, so the upper triangle slopes along z: 0.25 + 0.25 * (1 - t) = 0.3.
    const auto hits = hitsOf(ramp(), {{0.4, 2, 0.4}, kDown});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 2 - 0.3, 1e-9);
    const glm::dvec3 n = glm::normalize(hits[0].normal);
    EXPECT_NEAR(n.x, 0.0, 1e-12);
    // Falling towards +z, it faces +z: (0, 1, 0.25 * 65536) in grid units, times (2, 65536, 2).
    const glm::dvec3 expected = glm::normalize(glm::dvec3(0, 65536, 32768));
    EXPECT_NEAR(n.y, expected.y, 1e-12);
    EXPECT_NEAR(n.z, expected.z, 1e-12);
}

TEST(HeightField, LevelCellsGiveAnUpwardNormal) {
    const auto hits = hitsOf(ramp(), {{0.7, 2, 0.9}, kDown});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 2 - 0.25, 1e-9);
    const glm::dvec3 n = glm::normalize(hits[0].normal);
    EXPECT_NEAR(n.y, 1.0, 1e-12);
}

TEST(HeightField, MissesOutsideTheSquareAndAboveTheHeights) {
    EXPECT_TRUE(hitsOf(ramp(), {{1.5, 2, 0.5}, kDown}).empty());
    EXPECT_TRUE(hitsOf(ramp(), {{-1, 0.9, 0.5}, {1, 0, 0}}).empty());
}

TEST(HeightField, AGrazingRayCrossesTheSlopeOnce) {
    // Along x at height 0.3 and z = 0.1 (t = 0.2 in cell units). The first cell's lower triangle,
    // 0.25 + 0.25 s, reaches 0.3 at s = 0.2: x = 0.1. Its upper triangle stands at 0.45 there. The
    // second cell's lower triangle falls from the crest, 0.5 - 0.25 s - 0.25 t, to 0.3 at s = 0.6:
    // x = 0.8.
    const auto hits = hitsOf(ramp(), {{-1, 0.3, 0.1}, {1, 0, 0}});
    ASSERT_EQ(hits.size(), 2u);
    const double a = std::min(hits[0].distance, hits[1].distance), b = std::max(hits[0].distance, hits[1].distance);
    EXPECT_NEAR(a, 1.1, 1e-9);
    EXPECT_NEAR(b, 1.8, 1e-9);
    LocalHit nearest;
    ASSERT_TRUE(heightFieldNearestHit(ramp(), {{-1, 0.3, 0.1}, {1, 0, 0}}, 1e-9, INFINITY, nearest));
    EXPECT_NEAR(nearest.distance, 1.1, 1e-9);
}

TEST(HeightField, SmoothNormalAtAGridPointIsItsStoredNormal) {
    // Grid point (2, 2) is a corner whose one triangle is level: its normal is straight up.
    const auto level = hitsOf(ramp(true), {{1 - 1e-9, 2, 1 - 1e-9}, kDown});
    ASSERT_EQ(level.size(), 1u);
    EXPECT_NEAR(glm::normalize(level[0].normal).y, 1.0, 1e-6);
    // Halfway along the cell edge from (0, 0) (normals averaged from one tilted triangle) to (1, 0):
    // the blend leans towards -x, less steeply than the flat lower triangle.
    const auto hits = hitsOf(ramp(true), {{0.25, 2, 1e-9}, kDown});
    ASSERT_FALSE(hits.empty());
    const glm::dvec3 n = glm::normalize(hits[0].normal);
    EXPECT_LT(n.x, 0.0);
    EXPECT_GT(n.x, glm::normalize(glm::dvec3(-32768, 65536, 0)).x);
}

TEST(HeightField, SmoothNormalAtTheOriginCornerFollowsItsOnlyTriangle) {
    // Grid point (0, 0) has one fan triangle, towards (1, 0) and (0, 1): the lower triangle's normal,
    // stored as 16-bit fixed point in grid units: (-16384, 1, 0) normalised is (-1, 6.1e-5, 0), and
    // 32767 times that truncates to (-32766, 1, 0), half the true upward part: this steep a slope
    // comes out at 45 degrees instead of the facet's 63.
    const auto hits = hitsOf(ramp(true), {{1e-9, 2, 1e-9}, kDown});
    ASSERT_EQ(hits.size(), 1u);
    const glm::dvec3 n = glm::normalize(hits[0].normal);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-32766 * 2.0, 1 * 65536.0, 0));
    EXPECT_NEAR(n.x, expected.x, 1e-7);
    EXPECT_NEAR(n.y, expected.y, 1e-7);
    // Without the truncation it would be the facet's own normal.
    EXPECT_GT(std::abs(n.x - glm::normalize(glm::dvec3(-16384 * 2.0, 65536.0, 0)).x), 0.1);
}

TEST(HeightField, InsideIsBelowTheSurface) {
    EXPECT_TRUE(heightFieldInside(ramp(), {0.25, 0.37, 0.1}));
    EXPECT_FALSE(heightFieldInside(ramp(), {0.25, 0.38, 0.1}));
    EXPECT_TRUE(heightFieldInside(ramp(), {0.75, 0.2, 0.75}));
    EXPECT_FALSE(heightFieldInside(ramp(), {1.2, 0.1, 0.5}));
}

TEST(HeightField, WaterLevelCutsTheFieldOff) {
    // Everything at 0.25 lies below a water level of 0.3: no surface, but the space below the water
    // level is inside.
    const HeightField flooded = fieldOf({16384, 16384, 16384, 16384, 16384, 16384, 16384, 16384, 16384}, false, 0.3);
    EXPECT_TRUE(hitsOf(flooded, {{0.5, 2, 0.5}, kDown}).empty());
    EXPECT_TRUE(heightFieldInside(flooded, {0.5, 0.29, 0.5}));
    EXPECT_FALSE(heightFieldInside(flooded, {0.5, 0.31, 0.5}));
}

TEST(HeightField, BoxHoldsTheHeightsWithPovRaysMargin) {
    const BoundingBox box = heightFieldBox(ramp());
    EXPECT_NEAR(box.minimum.y, (16384 - 1e-3) / 65536.0, 1e-15);
    EXPECT_NEAR(box.maximum.y, (32768 + 1e-3) / 65536.0, 1e-15);
    EXPECT_EQ(box.maximum.x, 1.0);
}

}  // namespace
}  // namespace povtrace
