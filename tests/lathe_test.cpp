// Lathes and surfaces of revolution: hits, misses, normals and insides against values worked out by
// hand, and POV-Ray's own numbers for the bottle of language/trace-wicker.pov.

#include "geometry/lathe.h"
#include "geometry/polynomial_solver.h"
#include "geometry/sor.h"
#include "tests/shape_test_support.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace povtrace {
namespace {

// ---- The solver

TEST(PolynomialSolver, ClosedFormsAndSturmWithoutTheSmallRootRule) {
    PolynomialRoots roots;
    // 2 (x - 1)(x - 3): a quadratic.
    const double quadratic[] = {2, -8, 6};
    ASSERT_EQ(solvePolynomial(2, quadratic, false, 0.0, roots), 2);
    EXPECT_NEAR(std::max(roots[0], roots[1]), 3, 1e-12);
    EXPECT_NEAR(std::min(roots[0], roots[1]), 1, 1e-12);
    // A discriminant within 1e-10 of zero: one double root.
    const double touching[] = {1, -2, 1 - 1e-12};
    ASSERT_EQ(solvePolynomial(2, touching, false, 0.0, roots), 1);
    EXPECT_NEAR(roots[0], 1, 1e-12);
    // A tiny leading coefficient is dropped: 1e-11 x^2 + x - 2 is taken as linear.
    const double nearlyLinear[] = {1e-11, 1, -2};
    ASSERT_EQ(solvePolynomial(2, nearlyLinear, false, 0.0, roots), 1);
    EXPECT_DOUBLE_EQ(roots[0], 2);
    // (x + 1)(x - 2)(x - 5): the closed form finds all three, Sturm only the positive ones.
    const double cubic[] = {1, -6, 3, 10};
    EXPECT_EQ(solvePolynomial(3, cubic, false, 0.0, roots), 3);
    ASSERT_EQ(solvePolynomial(3, cubic, true, 0.0, roots), 2);
    EXPECT_NEAR(std::min(roots[0], roots[1]), 2, 1e-9);
    EXPECT_NEAR(std::max(roots[0], roots[1]), 5, 1e-9);
    // (x - 1)(x - 2)(x - 3)(x - 4), in closed form.
    const double quartic[] = {1, -10, 35, -50, 24};
    ASSERT_EQ(solvePolynomial(4, quartic, false, 0.0, roots), 4);
    std::sort(roots.begin(), roots.begin() + 4);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(roots[i], i + 1, 1e-9);
    // (x^2 - 0.25)(x - 0.5)(x - 2)(x^2 + 1): a sextic, always by Sturm: 0.5 (double) and 2.
    // Expanded: (x^2 - 0.25)(x^2 + 1) = x^4 + 0.75 x^2 - 0.25; (x - 0.5)(x - 2) = x^2 - 2.5 x + 1.
    const double sextic[] = {1, -2.5, 1.75, -1.875, 0.5, 0.625, -0.25};
    const int n = solvePolynomial(6, sextic, false, 0.0, roots);
    ASSERT_GE(n, 2);
    ASSERT_LE(n, 6);
    std::vector<double> found(roots.begin(), roots.begin() + n);
    std::sort(found.begin(), found.end());
    EXPECT_NEAR(found.front(), 0.5, 1e-6);
    EXPECT_NEAR(found.back(), 2, 1e-9);
}

// ---- Lathe

// A closed cylinder of radius 1 from height 0 to 2, its outline counter-clockwise in the r-y plane.
Lathe linearCylinder() {
    Lathe lathe;
    lathe.points = {{0, 0}, {1, 0}, {1, 2}, {0, 2}};
    return lathe;
}

TEST(Lathe, LinearSideAndEnds) {
    const Lathe lathe = linearCylinder();
    // A level ray through the axis: the side at z = -1 and z = 1, normals out.
    const auto side = sortedHits(lathe, Ray{{0, 1, -5}, {0, 0, 1}});
    ASSERT_EQ(side.size(), 2u);
    EXPECT_NEAR(side[0].distance, 4, 1e-12);
    EXPECT_NEAR(side[1].distance, 6, 1e-12);
    expectDirection(side[0].normal, {0, 0, -1});
    expectDirection(side[1].normal, {0, 0, 1});
    // Straight down at radius 0.5: the top (w = 0.5 along <1,2> to <0,2>), then the bottom.
    const auto ends = sortedHits(lathe, Ray{{0.5, 5, 0}, {0, -1, 0}});
    ASSERT_EQ(ends.size(), 2u);
    EXPECT_NEAR(ends[0].distance, 3, 1e-12);
    EXPECT_NEAR(ends[1].distance, 5, 1e-12);
    expectDirection(ends[0].normal, {0, 1, 0});
    expectDirection(ends[1].normal, {0, -1, 0});
    // Distances are in units of the direction given.
    const auto half = sortedHits(lathe, Ray{{0, 1, -5}, {0, 0, 2}});
    ASSERT_EQ(half.size(), 2u);
    EXPECT_NEAR(half[0].distance, 2, 1e-12);
}

TEST(Lathe, LinearMisses) {
    const Lathe lathe = linearCylinder();
    EXPECT_TRUE(sortedHits(lathe, Ray{{0, 2.5, -5}, {0, 0, 1}}).empty());  // above it
    EXPECT_TRUE(sortedHits(lathe, Ray{{1.2, 1, -5}, {0, 0, 1}}).empty());  // beside it
    EXPECT_TRUE(sortedHits(lathe, Ray{{0, 1, -5}, {0, 0, -1}}).empty());   // away from it
    // From inside, only the way out.
    const auto out = sortedHits(lathe, Ray{{0, 1, 0}, {1, 0, 0}});
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NEAR(out[0].distance, 1, 1e-12);
}

TEST(Lathe, LinearInside) {
    const Lathe lathe = linearCylinder();
    EXPECT_TRUE(latheInside(lathe, {0.5, 1, 0}));
    EXPECT_TRUE(latheInside(lathe, {0, 1.9, -0.7}));
    EXPECT_FALSE(latheInside(lathe, {1.5, 1, 0}));
    EXPECT_FALSE(latheInside(lathe, {0.5, 2.5, 0}));
    EXPECT_FALSE(latheInside(lathe, {0.5, -0.5, 0}));
}

// One cubic piece from <1,0> to <1,1>, guided by <2,-1> and <2,2>: x(w) = 0.5 w^2 - 0.5 w + 1,
// y(w) = w, so the radius at height y is 1 - 0.5 y (1 - y): a waist of 0.875 at y = 0.5.
Lathe cubicWaist() {
    Lathe lathe;
    lathe.spline = OutlineSpline::Cubic;
    lathe.points = {{2, -1}, {1, 0}, {1, 1}, {2, 2}};
    return lathe;
}

TEST(Lathe, CubicLevelRayAtTheWaist) {
    const auto hits = sortedHits(cubicWaist(), Ray{{-5, 0.5, 0}, {1, 0, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[0].distance, 5 - 0.875, 1e-9);
    EXPECT_NEAR(hits[1].distance, 5 + 0.875, 1e-9);
    expectDirection(hits[0].normal, {-1, 0, 0});
}

TEST(Lathe, CubicSlantedRayAndItsNormal) {
    // Aimed at the surface point at height 0.25, radius 0.90625, on the -z side.
    const glm::dvec3 target(0, 0.25, -0.90625), origin(0, 0.75, -5);
    const auto hits = sortedHits(cubicWaist(), Ray{origin, target - origin});
    ASSERT_FALSE(hits.empty());
    EXPECT_NEAR(hits[0].distance, 1, 1e-9);
    // The radius falls by 0.25 per unit of height there: the normal leans up by that.
    expectDirection(hits[0].normal, {0, 0.25, -1});
    // The open tube has no ends: a ray down the axis meets nothing.
    EXPECT_TRUE(sortedHits(cubicWaist(), Ray{{0, 5, 0}, {0, -1, 0}}).empty());
}

TEST(Lathe, CubicInside) {
    // Inside between the axis-side edge of the outline (here its waist, 0.875) and the outline; as
    // in POV-Ray, nearer the axis than the outline ever comes is the lathe's hole.
    EXPECT_TRUE(latheInside(cubicWaist(), {0.9, 0.05, 0}));     // the radius is 0.976 there
    EXPECT_FALSE(latheInside(cubicWaist(), {0.88, 0.5, 0}));    // beyond the waist
    EXPECT_FALSE(latheInside(cubicWaist(), {0.5, 0.5, 0.5}));   // in the hole
    EXPECT_FALSE(latheInside(cubicWaist(), {0.95, 1.5, 0}));    // above it
}

// language/trace-wicker.pov's bottle: POV-Ray's trace() from <50, 1, 0> along -x, with the lathe
// scaled by 50, gives <10.34900, 1, 0> and normal <0.4616, -0.8871, 0>.
TEST(Lathe, TraceWickerBottleAsPovRay) {
    Lathe bottle;
    bottle.spline = OutlineSpline::Cubic;
    bottle.points = {{0.036140, 0.004819}, {0.228886, 0.036140}, {0.293938, 0.279482}, {0.106010, 0.599923},
                     {0.055415, 0.850493}, {0.103601, 0.951684}, {0.072280, 0.990234}, {0.038549, 0.963731},
                     {0.062643, 0.619197}, {0.277073, 0.257798}, {0.185518, 0.038549}, {0.014456, 0.060233},
                     {0.036140, 0.004819}, {0.228886, 0.036140}, {0.293938, 0.279482}};
    const auto hits = sortedHits(bottle, Ray{{1, 0.02, 0}, {-1, 0, 0}});
    ASSERT_FALSE(hits.empty());
    EXPECT_NEAR(1 - hits[0].distance, 10.34900 / 50, 0.000005 / 50);
    expectDirection(hits[0].normal, {0.4616, -0.8871, 0}, 1e-4);
    EXPECT_TRUE(latheInside(bottle, {0.15, 0.02, 0}));
    EXPECT_FALSE(latheInside(bottle, {0.25, 0.02, 0}));
    const RevolutionExtent extent = latheExtent(bottle);
    // POV-Ray's min_extent and max_extent: the curve overshoots its highest point and its widest.
    EXPECT_NEAR(extent.high, 1.000991, 1e-6);
    EXPECT_NEAR(extent.radius, 0.299235, 1e-6);
}

// ---- Sor

// r^2 = 1 + y from height 0 to 1: its points meet the radii 1 and sqrt 2, and its guide points
// make the end slopes of r^2 equal to 1.
Sor widening() {
    Sor sor;
    sor.points = {{std::sqrt(2.0) - 1, -1}, {1, 0}, {std::sqrt(2.0), 1}, {1 + 1 / std::sqrt(2.0), 2}};
    return sor;
}

TEST(Sor, SideCapsAndNormals) {
    // Level at height 0.5: |x| = sqrt 1.5, the normal <x, -1/2, z>.
    const auto level = sortedHits(widening(), Ray{{-5, 0.5, 0}, {1, 0, 0}});
    ASSERT_EQ(level.size(), 2u);
    EXPECT_NEAR(level[0].distance, 5 - std::sqrt(1.5), 1e-9);
    expectDirection(level[0].normal, {-std::sqrt(1.5), -0.5, 0});
    // Up the slope: (t - 5)^2 = 1 + 0.2 t meets the side at t = 3.68226 (the other root is above the
    // top), then the top cap at t = 5.
    const auto slanted = sortedHits(widening(), Ray{{0, 0, -5}, {0, 0.2, 1}});
    ASSERT_EQ(slanted.size(), 2u);
    EXPECT_NEAR(slanted[0].distance, (10.2 - std::sqrt(10.2 * 10.2 - 96)) / 2, 1e-9);
    EXPECT_NEAR(slanted[1].distance, 5, 1e-12);
    expectDirection(slanted[1].normal, {0, 1, 0});
    // Straight down: top cap, base cap (normal down).
    const auto down = sortedHits(widening(), Ray{{0.5, 3, 0}, {0, -1, 0}});
    ASSERT_EQ(down.size(), 2u);
    EXPECT_NEAR(down[0].distance, 2, 1e-12);
    EXPECT_NEAR(down[1].distance, 3, 1e-12);
    expectDirection(down[1].normal, {0, -1, 0});
}

TEST(Sor, OpenHasNoCapsAndMisses) {
    Sor sor = widening();
    sor.open = true;
    EXPECT_TRUE(sortedHits(sor, Ray{{0.5, 3, 0}, {0, -1, 0}}).empty());
    EXPECT_TRUE(sortedHits(sor, Ray{{-5, 1.5, 0}, {1, 0, 0}}).empty());
    EXPECT_TRUE(sortedHits(sor, Ray{{-5, 0.5, 2}, {1, 0, 0}}).empty());
}

TEST(Sor, Inside) {
    EXPECT_TRUE(sorInside(widening(), {1.1, 0.5, 0}));   // 1.21 < 1.5
    EXPECT_FALSE(sorInside(widening(), {1.1, 0.1, 0}));  // 1.21 > 1.1
    EXPECT_FALSE(sorInside(widening(), {0, 1.2, 0}));
    const RevolutionExtent extent = sorExtent(widening());
    EXPECT_NEAR(extent.radius, std::sqrt(2.0), 1e-12);
    EXPECT_EQ(extent.low, 0);
    EXPECT_EQ(extent.high, 1);
}

}  // namespace
}  // namespace povtrace
