// Prisms: hits, misses, normals and insides of linear and conic sweeps against values worked out by
// hand, and the way POV-Ray walks an outline of several loops.

#include "geometry/prism.h"
#include "geometry/spline_segment.h"
#include "tests/shape_test_support.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace povtrace {
namespace {

// The square from -1 to 1, counter-clockwise seen from below, closed, from height h1 to h2.
Prism square(double h1, double h2, bool conic = false) {
    Prism prism;
    prism.conicSweep = conic;
    prism.height1 = h1;
    prism.height2 = h2;
    prism.points = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
    return prism;
}

TEST(Prism, LinearSidesAndCaps) {
    const auto side = sortedHits(square(0, 1), Ray{{0, 0.5, -5}, {0, 0, 1}});
    ASSERT_EQ(side.size(), 2u);
    EXPECT_NEAR(side[0].distance, 4, 1e-12);
    EXPECT_NEAR(side[1].distance, 6, 1e-12);
    expectDirection(side[0].normal, {0, 0, -1});
    expectDirection(side[1].normal, {0, 0, 1});
    // Both caps, each with POV-Ray's normal: straight up.
    const auto caps = sortedHits(square(0, 1), Ray{{0.2, 5, 0.3}, {0, -1, 0}});
    ASSERT_EQ(caps.size(), 2u);
    EXPECT_NEAR(caps[0].distance, 4, 1e-12);
    EXPECT_NEAR(caps[1].distance, 5, 1e-12);
    expectDirection(caps[0].normal, {0, 1, 0});
    expectDirection(caps[1].normal, {0, 1, 0});
}

TEST(Prism, LinearMissesAndOpen) {
    EXPECT_TRUE(sortedHits(square(0, 1), Ray{{0, 1.5, -5}, {0, 0, 1}}).empty());
    EXPECT_TRUE(sortedHits(square(0, 1), Ray{{1.5, 0.5, -5}, {0, 0, 1}}).empty());
    EXPECT_TRUE(sortedHits(square(0, 1), Ray{{1.5, 5, 0}, {0, -1, 0}}).empty());
    Prism open = square(0, 1);
    open.open = true;
    EXPECT_TRUE(sortedHits(open, Ray{{0.2, 5, 0.3}, {0, -1, 0}}).empty());
    EXPECT_EQ(sortedHits(open, Ray{{0, 0.5, -5}, {0, 0, 1}}).size(), 2u);
    Prism unclosed = square(0, 1);
    unclosed.unclosed = true;
    EXPECT_TRUE(sortedHits(unclosed, Ray{{0, 0.5, -5}, {0, 0, 1}}).empty());
}

TEST(Prism, LinearInside) {
    EXPECT_TRUE(prismInside(square(0, 1), {0.2, 0.5, 0.3}));
    EXPECT_TRUE(prismInside(square(0, 1), {0.2, 0, 0.3}));   // the bottom counts
    EXPECT_FALSE(prismInside(square(0, 1), {0.2, 1, 0.3}));  // the top does not
    EXPECT_FALSE(prismInside(square(0, 1), {1.5, 0.5, 0}));
}

TEST(Prism, TwoLoopsMakeAHole) {
    Prism frame = square(0, 1);
    for (const glm::dvec2 p : {glm::dvec2(-0.5, -0.5), {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}})
        frame.points.push_back(p);
    PrismOutline outline(frame);
    int pieces = 0;
    for (SplineSegment s; outline.next(s);) ++pieces;
    EXPECT_EQ(pieces, 8);  // the step from one loop to the next is no piece
    EXPECT_FALSE(prismInside(frame, {0, 0.5, 0}));
    EXPECT_TRUE(prismInside(frame, {0.75, 0.5, 0}));
    const auto hits = sortedHits(frame, Ray{{0, 0.5, -5}, {0, 0, 1}});
    ASSERT_EQ(hits.size(), 4u);
    EXPECT_NEAR(hits[1].distance, 4.5, 1e-12);
    // POV-Ray's normal follows the loop: the hole, run the same way round as the outside, faces
    // into the frame.
    expectDirection(hits[1].normal, {0, 0, -1});
}

TEST(Prism, ConicSweep) {
    // Heights 0.5 to 1: at height y the square is y across each half.
    const Prism frustum = square(0.5, 1, true);
    const auto side = sortedHits(frustum, Ray{{0, 0.8, -5}, {0, 0, 1}});
    ASSERT_EQ(side.size(), 2u);
    EXPECT_NEAR(side[0].distance, 4.2, 1e-12);
    EXPECT_NEAR(side[1].distance, 5.8, 1e-12);
    expectDirection(side[0].normal, {0, -1, -1});  // the face z = -y leans out and down
    const auto caps = sortedHits(frustum, Ray{{0.3, 5, 0.2}, {0, -1, 0}});
    ASSERT_EQ(caps.size(), 2u);
    EXPECT_NEAR(caps[0].distance, 4, 1e-12);
    EXPECT_NEAR(caps[1].distance, 4.5, 1e-12);
    // A vertical ray outside the base but inside the top meets the top only.
    const auto top = sortedHits(frustum, Ray{{0.8, 5, 0}, {0, -1, 0}});
    ASSERT_EQ(top.size(), 1u);
    EXPECT_NEAR(top[0].distance, 4, 1e-12);
    EXPECT_TRUE(prismInside(frustum, {0.3, 0.8, 0.2}));
    EXPECT_FALSE(prismInside(frustum, {0.7, 0.6, 0}));
    EXPECT_FALSE(prismInside(frustum, {0.1, 0.3, 0}));
    const PrismExtent extent = prismExtent(frustum);
    EXPECT_EQ(extent.low, glm::dvec3(-1, 0.5, -1));
    EXPECT_EQ(extent.high, glm::dvec3(1, 1, 1));
}

TEST(Prism, CubicOutlineThroughItsPoints) {
    // A Catmull-Rom loop through four points of a diamond, with guide points around it.
    Prism diamond;
    diamond.spline = OutlineSpline::Cubic;
    diamond.points = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}, {0, 1}, {1, 0}, {0, -1}};
    PrismOutline outline(diamond);
    int pieces = 0;
    for (SplineSegment s; outline.next(s);) {
        ++pieces;
        EXPECT_NEAR(glm::length(s.at(0)), 1, 1e-12);  // each piece starts on a point
    }
    EXPECT_EQ(pieces, 4);
    // Along x through the middle the outline passes through <-1, 0> and <1, 0>.
    const auto hits = sortedHits(diamond, Ray{{-5, 0.5, 0}, {1, 0, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 4, 1e-9);
    EXPECT_NEAR(hits[1].distance, 6, 1e-9);
    EXPECT_TRUE(prismInside(diamond, {0.6, 0.5, 0}));
    EXPECT_FALSE(prismInside(diamond, {1.1, 0.5, 0}));
}

}  // namespace
}  // namespace povtrace
