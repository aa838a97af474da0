// poly, cubic and quartic: the ray's polynomial, POV-Ray's root solvers (closed forms and Sturm
// sequences, with their thresholds), the hits, normals and inside tests of the surfaces, and where
// the parser puts polynomial { xyz(i,j,k): c } terms. Expected values are worked out by hand.

#include "geometry/bounds.h"
#include "geometry/intersect.h"
#include "geometry/polynomial_solver.h"
#include "geometry/polynomial_surface.h"
#include "lexer/source.h"
#include "parser/parser.h"
#include "tests/shape_test_support.h"
#include "tests/scene_objects.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace povtrace {
namespace {

using Term = std::tuple<int, int, int>;

// A polynomial of the given order from its nonzero terms x^i y^j z^k, in POV-Ray's coefficient order
// (falling power of x, then y, then z), counted out here independently of the parser.
Polynomial polynomialOf(int order, const std::map<Term, double>& terms, bool sturm = false) {
    Polynomial p;
    p.order = order;
    p.sturm = sturm;
    for (int i = order; i >= 0; --i)
        for (int j = order - i; j >= 0; --j)
            for (int k = order - i - j; k >= 0; --k) {
                const auto found = terms.find({i, j, k});
                p.coefficients.push_back(found == terms.end() ? 0.0 : found->second);
            }
    return p;
}

// (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2): the torus about y, as objects/quartic/torus.pov.
Polynomial quarticTorus(double R, double r, bool sturm = false) {
    const double k = R * R - r * r;
    return polynomialOf(4, {{{4, 0, 0}, 1}, {{2, 2, 0}, 2}, {{2, 0, 2}, 2}, {{2, 0, 0}, 2 * k - 4 * R * R},
                            {{0, 4, 0}, 1}, {{0, 2, 2}, 2}, {{0, 2, 0}, 2 * k}, {{0, 0, 4}, 1},
                            {{0, 0, 2}, 2 * k - 4 * R * R}, {{0, 0, 0}, k * k}},
                        sturm);
}

// x^2 + y^2 + z^2 - 1 as a poly of order 2.
Polynomial unitSphere() { return polynomialOf(2, {{{2, 0, 0}, 1}, {{0, 2, 0}, 1}, {{0, 0, 2}, 1}, {{0, 0, 0}, -1}}); }

// y - x^3: a cubic.
Polynomial cubicCurve() { return polynomialOf(3, {{{3, 0, 0}, -1}, {{0, 1, 0}, 1}}); }

std::vector<double> sorted(const PolynomialRoots& roots, int count) {
    std::vector<double> r(roots.begin(), roots.begin() + count);
    std::sort(r.begin(), r.end());
    return r;
}

void expectRoots(const std::vector<double>& actual, const std::vector<double>& expected, double tolerance = 1e-9) {
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << i;
}

// ---------------------------------------------------------------------------------------------------
// The ray's polynomial

TEST(PolynomialSurface, RayPolynomialOfTheSphere) {
    // |o + t d|^2 - 1 with o = (0, 0, -5), d = (0, 0, 1): t^2 - 10 t + 24.
    const std::vector<double> c = rayPolynomial(unitSphere(), {0, 0, -5}, {0, 0, 1});
    expectRoots(c, {1, -10, 24}, 0);
}

TEST(PolynomialSurface, RayPolynomialOfTheCubic) {
    // y - x^3 along (-5 + t, 8, 0): -(t - 5)^3 + 8 = -t^3 + 15 t^2 - 75 t + 133.
    const std::vector<double> c = rayPolynomial(cubicCurve(), {-5, 8, 0}, {1, 0, 0});
    expectRoots(c, {-1, 15, -75, 133}, 0);
}

// ---------------------------------------------------------------------------------------------------
// The solvers

TEST(PolynomialSolver, QuarticByVietaAndBySturmAgree) {
    // (t - 1)(t - 2)(t - 3)(t - 4) = t^4 - 10 t^3 + 35 t^2 - 50 t + 24.
    const double c[] = {1, -10, 35, -50, 24};
    PolynomialRoots roots;
    expectRoots(sorted(roots, solveQuarticPov(c, roots.data())), {1, 2, 3, 4});
    expectRoots(sorted(roots, solveSturm(4, c, roots.data())), {1, 2, 3, 4});
}

TEST(PolynomialSolver, CubicThreeRootsAndOne) {
    // (t + 1)(t - 2)(t - 3) = t^3 - 4 t^2 + t + 6; t^3 - 1 has the single real root 1.
    const double three[] = {1, -4, 1, 6}, one[] = {1, 0, 0, -1};
    PolynomialRoots roots;
    expectRoots(sorted(roots, solveCubicPov(three, roots.data())), {-1, 2, 3});
    expectRoots(sorted(roots, solveCubicPov(one, roots.data())), {1});
}

TEST(PolynomialSolver, SturmFindsOnlyPositiveRoots) {
    // (t + 1)(t - 2)(t - 3): the closed form finds -1 too, the Sturm sequence only [0, 1e7].
    const double c[] = {1, -4, 1, 6};
    PolynomialRoots roots;
    expectRoots(sorted(roots, solvePolynomial(3, c, true, 0.0, roots)), {2, 3});
    expectRoots(sorted(roots, solvePolynomial(3, c, false, 0.0, roots)), {-1, 2, 3});
}

TEST(PolynomialSolver, NearlyDoubleRootOfAQuadraticIsOne) {
    // t^2 - 2 t + (1 - 1e-12): the discriminant 4e-12 is below 1e-10, so POV-Ray keeps one root, 1.
    const double c[] = {1, -2, 1 - 1e-12};
    PolynomialRoots roots;
    expectRoots(sorted(roots, solveQuadraticPov(c, roots.data())), {1}, 1e-15);
}

TEST(PolynomialSolver, RootNearZeroIsDividedOut) {
    // t (t - 1)(t - 2) + 1e-6 (t - 1)(t - 2): the root near -1e-6 goes and leaves t^2 - 3 t + 2.
    // (t + 1e-6)(t - 1)(t - 2) = t^3 + (-3 + 1e-6) t^2 + (2 - 3e-6) t + 2e-6.
    const double c[] = {1, -3 + 1e-6, 2 - 3e-6, 2e-6};
    PolynomialRoots roots;
    const std::vector<double> kept = sorted(roots, solvePolynomial(3, c, false, 1e-4, roots));
    ASSERT_EQ(kept.size(), 2u);
    EXPECT_NEAR(kept[0], 1, 1e-5);
    EXPECT_NEAR(kept[1], 2, 1e-5);
    EXPECT_EQ(solvePolynomial(3, c, false, 0.0, roots), 3);
}

TEST(PolynomialSolver, TinyLeadingCoefficientsLowerTheDegree) {
    // 1e-12 t^3 + t^2 - 3 t + 2: below 1e-10 the cubic term is dropped and the quadratic solved.
    const double c[] = {1e-12, 1, -3, 2};
    PolynomialRoots roots;
    expectRoots(sorted(roots, solvePolynomial(3, c, false, 0.0, roots)), {1, 2}, 1e-12);
}

TEST(PolynomialSolver, HighDegreeBySturm) {
    // (t - 1)(t - 2)(t - 3)(t - 4)(t - 5) = t^5 - 15 t^4 + 85 t^3 - 225 t^2 + 274 t - 120.
    const double c[] = {1, -15, 85, -225, 274, -120};
    PolynomialRoots roots;
    expectRoots(sorted(roots, solvePolynomial(5, c, false, 1e-4, roots)), {1, 2, 3, 4, 5}, 1e-8);
}

// ---------------------------------------------------------------------------------------------------
// Surfaces

TEST(PolynomialSurface, QuarticTorusMatchesTheTorus) {
    const SceneObject quartic = object(quarticTorus(2, 0.5));
    const SceneObject sturm = object(quarticTorus(2, 0.5, true));
    const SceneObject torus = object(Torus{2, 0.5, false});
    for (const Ray& ray : {Ray{{-5, 0, 0}, {1, 0, 0}}, Ray{{0, 0, -5}, {0, 0, 1}}, Ray{{-5, 0.3, 0.2}, {1, 0, 0}},
                           Ray{{-4, 1, 0.3}, glm::normalize(glm::dvec3(1, -0.5, 0.1))}, Ray{{0, 0, -5}, {0, 0, 2}}}) {
        const std::vector<double> expected = hitDistances(torus, ray);
        ASSERT_FALSE(expected.empty());
        expectRoots(hitDistances(quartic, ray), expected, 1e-7);
        expectRoots(hitDistances(sturm, ray), expected, 1e-7);
    }
    EXPECT_TRUE(hitDistances(quartic, Ray{{0, 5, 0}, {0, -1, 0}}).empty());  // down the hole
    EXPECT_TRUE(hitDistances(quartic, Ray{{-5, 1, 0}, {1, 0, 0}}).empty());  // over the top
}

TEST(PolynomialSurface, QuarticTorusNormalsAndInside) {
    const SceneObject quartic = object(quarticTorus(2, 0.5));
    const auto outer = nearestHit(quartic, Ray{{-5, 0, 0}, {1, 0, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(outer);
    EXPECT_NEAR(outer->distance, 2.5, 1e-9);
    expectDirection(outer->normal, {-1, 0, 0});
    // On the tube's top, at (0, 0.5, -2): the normal points up.
    const auto top = nearestHit(quartic, Ray{{0, 3, -2}, {0, -1, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(top);
    EXPECT_NEAR(top->distance, 2.5, 1e-9);
    expectDirection(top->normal, {0, 1, 0});
    EXPECT_TRUE(inside(quartic, {2, 0, 0}));
    EXPECT_TRUE(inside(quartic, {0, 0.4, -2}));
    EXPECT_FALSE(inside(quartic, {0, 0, 0}));
    EXPECT_FALSE(inside(quartic, {3, 0, 0}));
}

TEST(PolynomialSurface, SphereAsPolyOfOrderTwo) {
    const SceneObject sphere = object(unitSphere());
    expectRoots(hitDistances(sphere, Ray{{0, 0, -5}, {0, 0, 1}}), {4, 6});
    // A direction of length 2 halves the distances.
    expectRoots(hitDistances(sphere, Ray{{0, 0, -5}, {0, 0, 2}}), {2, 3});
    const auto hit = nearestHit(sphere, Ray{{0.6, 0, -5}, {0, 0, 1}}, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4.2, 1e-12);  // z = -0.8
    expectDirection(hit->normal, {0.6, 0, -0.8});
    EXPECT_TRUE(hitDistances(sphere, Ray{{0, 1.5, -5}, {0, 0, 1}}).empty());
    EXPECT_TRUE(inside(sphere, {0, 0, 0}));
    EXPECT_FALSE(inside(sphere, {2, 0, 0}));
}

TEST(PolynomialSurface, RootsWithinTheDepthToleranceAreTheSurfaceTheRayLeaves) {
    // From (0, 0, -1) on the sphere: the root at 0 is dropped, the far side at 2 stays.
    expectRoots(hitDistances(object(unitSphere()), Ray{{0, 0, -1}, {0, 0, 1}}), {2});
}

TEST(PolynomialSurface, InsideCountsTheSurfaceAndATolerance) {
    // POV-Ray's inside is value < 1e-4: a point just outside the unit sphere (value 5e-5) is in.
    const SceneObject sphere = object(unitSphere());
    EXPECT_TRUE(inside(sphere, {1, 0, 0}));
    EXPECT_TRUE(inside(sphere, {std::sqrt(1 + 5e-5), 0, 0}));
    EXPECT_FALSE(inside(sphere, {std::sqrt(1 + 2e-4), 0, 0}));
}

TEST(PolynomialSurface, Cubic) {
    const SceneObject cubic = object(cubicCurve());
    // Along x at y = 8: the one real crossing, x = 2.
    const auto hit = nearestHit(cubic, Ray{{-5, 8, 0}, {1, 0, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 7, 1e-9);
    expectDirection(hit->normal, {-12, 1, 0});  // the gradient (-3 x^2, 1, 0)
    expectRoots(hitDistances(cubic, Ray{{-5, 8, 0}, {1, 0, 0}}), {7});
    // A slanted ray: (t, -1 + t, 0) meets y = x^3 where t^3 - t + 1 = 0, t = -1.3247... behind it:
    // nothing ahead.
    EXPECT_TRUE(hitDistances(cubic, Ray{{0, -1, 0}, glm::normalize(glm::dvec3(1, 1, 0))}).empty());
    EXPECT_TRUE(inside(cubic, {0, -1, 0}));
    EXPECT_FALSE(inside(cubic, {0, 1, 0}));
}

TEST(PolynomialSurface, RayWhosePolynomialIsLinearMissesAsInPovRay) {
    // Along y the cubic y - x^3 is linear in t (its t^3 and t^2 terms vanish exactly): POV-Ray solves
    // only degrees above one there, so the ray passes through the surface without a hit.
    EXPECT_TRUE(hitDistances(object(cubicCurve()), Ray{{2, -10, 0}, {0, 1, 0}}).empty());
}

TEST(PolynomialSurface, SexticBySturm) {
    // (x^2 + y^2 + z^2)^3 - 1: the unit sphere again, of order 6, always solved by Sturm sequences.
    const Polynomial p = polynomialOf(6, {{{6, 0, 0}, 1}, {{4, 2, 0}, 3}, {{4, 0, 2}, 3}, {{2, 4, 0}, 3},
                                          {{2, 2, 2}, 6}, {{2, 0, 4}, 3}, {{0, 6, 0}, 1}, {{0, 4, 2}, 3},
                                          {{0, 2, 4}, 3}, {{0, 0, 6}, 1}, {{0, 0, 0}, -1}});
    const SceneObject sextic = object(p);
    expectRoots(hitDistances(sextic, Ray{{0, 0, -5}, {0, 0, 1}}), {4, 6}, 1e-9);
    const auto hit = nearestHit(sextic, Ray{{0.6, 0, -5}, {0, 0, 1}}, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4.2, 1e-9);
    expectDirection(hit->normal, {0.6, 0, -0.8});
    EXPECT_TRUE(inside(sextic, {0.5, 0.5, 0}));
    EXPECT_FALSE(inside(sextic, {1, 1, 0}));
}

TEST(PolynomialSurface, BoxIsUnboundedUnlessClippedOrBounded) {
    SceneObject free = object(unitSphere());
    EXPECT_TRUE(isUnbounded(bounds(free)));
    // POV-Ray: the first clipped_by object's box, narrowed to the bounded_by boxes, then moved.
    SceneObject clipped = free;
    clipped.clippedBy.push_back(object(Box{{-1, -1, -1}, {1, 2, 3}}));
    clipped.boundedBy.push_back(object(Box{{-2, -2, -2}, {2, 2, 2}}));
    clipped.transform = Transform::translation({1, 0, 0});
    const BoundingBox box = bounds(clipped);
    EXPECT_EQ(box.minimum, glm::dvec3(0, -1, -1));
    EXPECT_EQ(box.maximum, glm::dvec3(2, 2, 2));
}

// ---------------------------------------------------------------------------------------------------
// Parsing

TEST(PolynomialSurface, PolynomialTermsGoWherePovRayOrdersThem) {
    SourceManager sources;
    const FileId file = sources.add("polynomial_test.pov",
                                    "#version 3.7;\n"
                                    "polynomial { 4, xyz(3,0,0): 2, xyz(2,2,0): 3, xyz(0,1,1): 5, xyz(0,0,0): -7 }\n"
                                    "quartic { <1,0,0,2,3,0,0,0,0,0, 0,0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,5,0, 0,0,0,0,-7> }\n");
    const Scene scene = parseScene(sources, file, ParseOptions{}).scene;
    ASSERT_EQ(scene.objects.size(), 2u);
    const auto& terms = std::get<Polynomial>(scene.objects[0].shape);
    const auto& listed = std::get<Polynomial>(scene.objects[1].shape);
    // x^3 is the quartic's 4th coefficient, x^2 y^2 the 5th, y z the 29th, the constant the 35th.
    std::vector<double> expected(35, 0.0);
    expected[3] = 2, expected[4] = 3, expected[28] = 5, expected[34] = -7;
    EXPECT_EQ(terms.coefficients, expected);
    expected[0] = 1;
    EXPECT_EQ(listed.coefficients, expected);
}

}  // namespace
}  // namespace povtrace
