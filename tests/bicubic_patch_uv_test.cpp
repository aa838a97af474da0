// uv coordinates of a bicubic patch: where on its own (u, v) grid a ray meets it, and how uv_vectors
// spread over that grid (POV-Ray's Compute_Texture_UV). Values worked out by hand.

#include "geometry/bicubic_patch_hits.h"
#include "geometry/surface_uv.h"

#include <gtest/gtest.h>

namespace povtrace {
namespace {

// A flat patch in y = 0 whose control points are evenly spaced: point (i, j) at x = j, z = 3 - i, so
// the surface is x = 3 v, z = 3 - 3 u.
BicubicPatch flatPatch() {
    BicubicPatch patch;
    patch.type = 1;
    patch.flatness = 0.01;
    patch.uSteps = patch.vSteps = 3;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) patch.points[std::size_t(4 * i + j)] = glm::dvec3(j, 0, 3 - i);
    return patch;
}

TEST(BicubicPatchUv, HitsCarryThePatchsOwnParameters) {
    std::vector<LocalHit> hits;
    bicubicPatchHits(flatPatch(), Ray{{0.75, 5, 1.5}, {0, -1, 0}}, 0.0, 100.0, hits);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].parameters.x, 0.5, 1e-12);   // u, from z = 1.5
    EXPECT_NEAR(hits[0].parameters.y, 0.25, 1e-12);  // v, from x = 0.75
}

TEST(BicubicPatchUv, UvVectorsRunAlongTheGridsVFirst) {
    BicubicPatch patch = flatPatch();
    patch.uvCorners = {glm::dvec2(0, 0), glm::dvec2(2, 0), glm::dvec2(2, 1), glm::dvec2(0, 1)};
    // v = 0.5 goes halfway from corner 1 to corner 2, (1, 0), and from corner 4 to corner 3, (1, 1);
    // u = 0.25 a quarter of the way between those: (1, 0.25).
    const glm::dvec2 uv = bicubicPatchUv(patch, {0.25, 0.5});
    EXPECT_NEAR(uv.x, 1.0, 1e-12);
    EXPECT_NEAR(uv.y, 0.25, 1e-12);
}

}  // namespace
}  // namespace povtrace
