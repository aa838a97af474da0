// julia_fractal: with parameter 0 the quaternion z^2 set is the unit ball, whose hits, normals and
// inside test are known by hand; bounding radii follow POV-Ray's rule.

#include "geometry/julia_fractal_hits.h"
#include "tests/shape_test_support.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>

namespace povtrace {
namespace {

JuliaFractal ball(JuliaFunction function = JuliaFunction::Sqr) {
    JuliaFractal j;
    j.parameter = glm::dvec4(0.0);
    j.function = function;
    j.maxIteration = 20;
    j.precision = 100;
    return j;
}

TEST(JuliaFractal, ZeroParameterSquareIsTheUnitBall) {
    // |q|^(2^20) stays below the exit value 1 + 1e-7 squared only just inside |q| = 1.
    const auto hits = sortedHits(ball(), Ray{{0.6, 0, -5}, {0, 0, 1}});
    ASSERT_GE(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 4.2, 1e-5);
    const glm::dvec3 n = glm::normalize(hits[0].normal);
    EXPECT_NEAR(n.x, 0.6, 1e-3);
    EXPECT_NEAR(n.z, -0.8, 1e-3);
}

TEST(JuliaFractal, CubeOfZeroParameterIsTheUnitBallToo) {
    const auto hits = sortedHits(ball(JuliaFunction::Cube), Ray{{0, 0, -5}, {0, 0, 1}});
    ASSERT_GE(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 4.0, 1e-5);
}

TEST(JuliaFractal, DistancesAreInTheRaysOwnUnits) {
    const auto hits = sortedHits(ball(), Ray{{0, 0, -5}, {0, 0, 2}});
    ASSERT_GE(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 2.0, 1e-5);
}

TEST(JuliaFractal, MissesOutsideTheBall) {
    EXPECT_TRUE(sortedHits(ball(), Ray{{1.2, 0, -5}, {0, 0, 1}}).empty());
    EXPECT_TRUE(sortedHits(ball(), Ray{{0, 0, 5}, {0, 0, 1}}).empty());
}

TEST(JuliaFractal, InsideTest) {
    EXPECT_TRUE(juliaFractalInside(ball(), {0.5, 0.5, 0}));
    EXPECT_FALSE(juliaFractalInside(ball(), {0.8, 0.8, 0}));
    // The slice puts the fourth coordinate at w = 0.9: |q| > 1 although |p| is small.
    JuliaFractal sliced = ball();
    sliced.sliceDistance = 0.9;
    EXPECT_FALSE(juliaFractalInside(sliced, {0.5, 0, 0}));
    EXPECT_TRUE(juliaFractalInside(sliced, {0.3, 0, 0}));
}

TEST(JuliaFractal, BoundingRadius) {
    JuliaFractal j = ball();
    EXPECT_NEAR(juliaBoundingRadius(j), 1.0, 1e-6);
    j.parameter = {0.3, 0, 0.4, 0};
    EXPECT_NEAR(juliaBoundingRadius(j), 1.5, 1e-6);
    j.parameter = {2, 0, 0, 0};
    EXPECT_DOUBLE_EQ(juliaBoundingRadius(j), 2.0);
    j.algebra = JuliaAlgebra::Hypercomplex;
    EXPECT_DOUBLE_EQ(juliaBoundingRadius(j), 4.0);
}

}  // namespace
}  // namespace povtrace
