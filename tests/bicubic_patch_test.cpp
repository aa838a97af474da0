// The bicubic patch: a flat net (the square 0..3 in x and z at y = 0) must be hit where the ray
// crosses the square and missed outside it; a bent net (a cylinder-like arch) shows the triangles of
// the final pieces, the corner normals interpolated across them, and how flatness and the steps
// decide the subdivision.

#include "geometry/bicubic_patch_hits.h"
#include "scene/scene.h"
#include "tests/shape_test_support.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace povtrace {
namespace {

// Control point (i, j) at <i, height(i, j), j>.
template <typename Height>
BicubicPatch patchOf(Height height, int uSteps, int vSteps, double flatness = 0.0) {
    BicubicPatch patch;
    patch.uSteps = uSteps, patch.vSteps = vSteps, patch.flatness = flatness;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) patch.points[4 * i + j] = glm::dvec3(i, height(i, j), j);
    return patch;
}

const BicubicPatch kFlat = patchOf([](int, int) { return 0.0; }, 3, 3);
// An arch along u: control heights 0, 2, 2, 0, so the surface peaks at 1.5 for u = 1/2, x = 1.5.
const auto kArchHeight = [](int i, int) { return (i == 1 || i == 2) ? 2.0 : 0.0; };

TEST(BicubicPatch, FlatNetIsHitInsideItsSquareOnly) {
    const auto hits = sortedHits(kFlat, Ray{{1.2, 5, 0.7}, {0, -1, 0}});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 5.0, 1e-12);
    const glm::dvec3 n = glm::normalize(hits[0].normal);
    // dP/du = +x, dP/dv = +z: their cross product points down.
    EXPECT_NEAR(n.y, -1.0, 1e-12);
    EXPECT_TRUE(sortedHits(kFlat, Ray{{3.2, 5, 0.7}, {0, -1, 0}}).empty());
    EXPECT_TRUE(sortedHits(kFlat, Ray{{1.2, 5, -0.1}, {0, -1, 0}}).empty());
    EXPECT_TRUE(sortedHits(kFlat, Ray{{1.2, 5, 0.7}, {1, 0, 0}}).empty());
}

TEST(BicubicPatch, NetMathMatchesTheBernsteinForm) {
    const BezierNet net = bezierNetOf(patchOf(kArchHeight, 0, 0));
    glm::dvec3 p, n;
    bezierSurfacePoint(net, 0.5, 0.25, p, n);
    EXPECT_NEAR(p.x, 1.5, 1e-12);
    EXPECT_NEAR(p.y, 1.5, 1e-12);
    EXPECT_NEAR(p.z, 0.75, 1e-12);
    // At the crest dP/du is along x: the normal is -y (x cross z).
    EXPECT_NEAR(n.y, -1.0, 1e-12);
    BezierNet low, high;
    splitBezierNetInU(net, low, high);
    EXPECT_NEAR(low[3][0].y, 1.5, 1e-12);
    EXPECT_NEAR(high[0][2].x, 1.5, 1e-12);
    // A flat net lies in its corners' plane; the arch's middle points stand 2 off it.
    EXPECT_DOUBLE_EQ(bezierNetFlatness(bezierNetOf(kFlat)), 0.0);
    EXPECT_NEAR(bezierNetFlatness(net), 2.0, 1e-12);
}

TEST(BicubicPatch, UnsubdividedArchIsTwoFlatTriangles) {
    // No steps: the whole patch is the triangles between its corners, all at y = 0.
    const auto hits = sortedHits(patchOf(kArchHeight, 0, 0), Ray{{2.0, 5, 1.0}, {0, -1, 0}});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 5.0, 1e-12);
    // On the triangle (0,0) (1,1) (1,0) in (u, v) the hit has weights 1/3 for u = 0 and 2/3 for u = 1,
    // whose unit normals are (2, -1, 0) / sqrt 5 and (-2, -1, 0) / sqrt 5: the sum leans to -x as (-2, -3).
    const glm::dvec3 n = glm::normalize(hits[0].normal);
    EXPECT_NEAR(n.x, -2 / std::sqrt(13.0), 1e-12);
    EXPECT_NEAR(n.y, -3 / std::sqrt(13.0), 1e-12);
    EXPECT_NEAR(n.z, 0.0, 1e-12);
}

TEST(BicubicPatch, StepsBringTheTrianglesToTheSurface) {
    // One level of halving in u puts corners on the crest (1.5, 1.5): the low half's triangles lie in
    // the plane y = x.
    const auto hits = sortedHits(patchOf(kArchHeight, 1, 0), Ray{{1.2, 5, 1.0}, {0, -1, 0}});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 3.8, 1e-12);
    // Flat enough at once (2 < 3): the steps are not used.
    const auto flat = sortedHits(patchOf(kArchHeight, 1, 0, 3.0), Ray{{1.2, 5, 1.0}, {0, -1, 0}});
    ASSERT_EQ(flat.size(), 1u);
    EXPECT_NEAR(flat[0].distance, 5.0, 1e-12);
    // Up from below the arch meets it once; across it, in x, twice.
    EXPECT_EQ(sortedHits(patchOf(kArchHeight, 3, 3), Ray{{0.2, -1, 1.3}, {0, 1, 0}}).size(), 1u);
    EXPECT_EQ(sortedHits(patchOf(kArchHeight, 3, 3), Ray{{-1, 0.5, 1.3}, {1, 0, 0}}).size(), 2u);
}

TEST(BicubicPatch, HasASurfaceButNoInside) {
    const Shape shape = kFlat;
    EXPECT_TRUE(hasSurface(shape));
    EXPECT_FALSE(shapeInside(shape, {1, -0.1, 1}));
    EXPECT_FALSE(shapeInside(shape, {1, 0.1, 1}));
}

}  // namespace
}  // namespace povtrace
