// The geometry module: each primitive's hits (nearest, all, misses, grazing), inside tests, moved
// objects, CSG and clipping, polynomial roots and POV-Ray's bounding boxes.

#include "geometry/bounds.h"
#include "geometry/corner_weights.h"
#include "geometry/intersect.h"
#include "geometry/roots.h"
#include "tests/shape_test_support.h"
#include "tests/scene_objects.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

void expectVec(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = 1e-9) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

const Ray kAlongZ{{0, 0, -5}, {0, 0, 1}};

TEST(Roots, FindsEachRealRootInTheInterval) {
    // (t - 1)(t - 2)(t - 3)(t - 4)
    const auto roots = polynomialRoots({24, -50, 35, -10, 1}, 0, 10);
    ASSERT_EQ(roots.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(roots[i], i + 1, 1e-9);
    EXPECT_EQ(polynomialRoots({24, -50, 35, -10, 1}, 2.5, 3.5).size(), 1u);
    EXPECT_TRUE(polynomialRoots({1, 0, 1}, -10, 10).empty());  // t^2 + 1
}

TEST(Sphere, HitsBothSidesMissesAndGrazes) {
    const SceneObject s = object(Sphere{{0, 0, 0}, 1});
    const auto d = hitDistances(s, kAlongZ);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_NEAR(d[0], 4, 1e-12);
    EXPECT_NEAR(d[1], 6, 1e-12);
    EXPECT_TRUE(hitDistances(s, Ray{{0, 2, -5}, {0, 0, 1}}).empty());
    // A ray touching the sphere meets it where it touches.
    const auto grazing = hitDistances(s, Ray{{0, 1, -5}, {0, 0, 1}});
    ASSERT_FALSE(grazing.empty());
    EXPECT_NEAR(grazing[0], 5, 1e-6);
    const auto hit = nearestHit(s, kAlongZ, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    expectVec(hit->normal, {0, 0, -1});
    EXPECT_TRUE(inside(s, {0.5, 0, 0}));
    EXPECT_FALSE(inside(s, {1, 0, 0}));  // the surface is not inside
}

TEST(Sphere, MovedByItsTransformation) {
    const SceneObject s = object(Sphere{{0, 0, 0}, 1}, Transform::scaling({2, 1, 1}).then(Transform::translation({1, 0, 0})));
    const auto hit = nearestHit(s, Ray{{-5, 0, 0}, {1, 0, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4, 1e-12);  // at x = -1
    expectVec(hit->normal, {-1, 0, 0});
    EXPECT_TRUE(inside(s, {2.5, 0, 0}));
    EXPECT_FALSE(inside(s, {3.5, 0, 0}));
}

TEST(Plane, OneHitAndAHalfSpace) {
    const SceneObject p = object(Plane{{0, 1, 0}, 1});
    const auto hit = nearestHit(p, Ray{{0, 5, 0}, {0, -1, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4, 1e-12);
    EXPECT_TRUE(hitDistances(p, Ray{{0, 5, 0}, {1, 0, 0}}).empty());  // parallel
    EXPECT_TRUE(inside(p, {0, 0, 0}));
    EXPECT_TRUE(inside(p, {0, 1, 0}));  // POV-Ray counts the plane itself in
    EXPECT_FALSE(inside(p, {0, 2, 0}));
}

TEST(Box, SlabsNormalsAndFaces) {
    const SceneObject b = object(Box{{-1, -2, -3}, {1, 2, 3}});
    const auto d = hitDistances(b, kAlongZ);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_NEAR(d[0], 2, 1e-12);
    EXPECT_NEAR(d[1], 8, 1e-12);
    expectVec(nearestHit(b, Ray{{5, 0, 0}, {-1, 0, 0}}, 1e-9, INFINITY)->normal, {1, 0, 0});
    EXPECT_TRUE(hitDistances(b, Ray{{0, 3, -5}, {0, 0, 1}}).empty());
    EXPECT_TRUE(inside(b, {1, 0, 0}));  // faces count as inside
    EXPECT_FALSE(inside(b, {1.0001, 0, 0}));
    const SceneObject turned = object(Box{{-1, -1, -1}, {1, 1, 1}}, Transform::rotation({0, 45, 0}));
    EXPECT_NEAR(nearestHit(turned, kAlongZ, 1e-9, INFINITY)->distance, 5 - std::sqrt(2.0), 1e-9);
}

TEST(Cylinder, SideAndCaps) {
    const SceneObject c = object(Cylinder{{0, 0, 0}, {0, 1, 0}, 1, false});
    const auto side = nearestHit(c, Ray{{0, 0.5, -5}, {0, 0, 1}}, 1e-9, INFINITY);
    ASSERT_TRUE(side);
    EXPECT_NEAR(side->distance, 4, 1e-12);
    expectVec(side->normal, {0, 0, -1});
    const auto cap = nearestHit(c, Ray{{0.5, 5, 0}, {0, -1, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(cap);
    EXPECT_NEAR(cap->distance, 4, 1e-12);
    expectVec(cap->normal, {0, 1, 0});
    const SceneObject open = object(Cylinder{{0, 0, 0}, {0, 1, 0}, 1, true});
    EXPECT_TRUE(hitDistances(open, Ray{{0.5, 5, 0}, {0, -1, 0}}).empty());
    EXPECT_TRUE(inside(open, {0, 0.5, 0}));  // open or not, the inside is the same
    EXPECT_FALSE(inside(c, {0, 1.5, 0}));
}

TEST(Cone, SlopedSideNormal) {
    const SceneObject k = object(Cone{{0, 0, 0}, 1, {0, 1, 0}, 0, false});
    const auto hit = nearestHit(k, Ray{{0, 0.5, -5}, {0, 0, 1}}, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4.5, 1e-12);
    expectVec(hit->normal, glm::normalize(glm::dvec3(0, 1, -1)));
    EXPECT_TRUE(inside(k, {0.4, 0.5, 0}));
    EXPECT_FALSE(inside(k, {0.6, 0.5, 0}));
}

TEST(Disc, RingAndHalfSpaceInside) {
    const SceneObject d = object(Disc{{0, 0, 0}, {0, 1, 0}, 1, 0.5});
    EXPECT_EQ(hitDistances(d, Ray{{0.75, 5, 0}, {0, -1, 0}}).size(), 1u);
    EXPECT_TRUE(hitDistances(d, Ray{{0.25, 5, 0}, {0, -1, 0}}).empty());  // in the hole
    EXPECT_TRUE(hitDistances(d, Ray{{1.5, 5, 0}, {0, -1, 0}}).empty());
    EXPECT_TRUE(inside(d, {5, -0.1, 0}));  // below its plane, however far out
}

TEST(Torus, FourCrossingsThroughTheMiddle) {
    const SceneObject t = object(Torus{2, 0.5, false});
    const auto d = hitDistances(t, Ray{{-5, 0, 0}, {1, 0, 0}});
    ASSERT_EQ(d.size(), 4u);
    const double expected[] = {2.5, 3.5, 6.5, 7.5};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(d[i], expected[i], 1e-7);
    expectVec(nearestHit(t, Ray{{-5, 0, 0}, {1, 0, 0}}, 1e-9, INFINITY)->normal, {-1, 0, 0}, 1e-6);
    EXPECT_TRUE(hitDistances(t, Ray{{0, 5, 0}, {0, -1, 0}}).empty());  // down the hole
    EXPECT_TRUE(inside(t, {2, 0, 0}));
    EXPECT_FALSE(inside(t, {0, 0, 0}));
}

TEST(Triangle, PovRayNormalAndEdges) {
    const SceneObject t = object(Triangle{{glm::dvec3(-1, 0, -1), glm::dvec3(1, 0, -1), glm::dvec3(0, 0, 1)}});
    const auto hit = nearestHit(t, Ray{{0, 5, 0}, {0, -1, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 5, 1e-12);
    expectVec(hit->normal, {0, 1, 0});  // (C - A) x (B - A)
    EXPECT_TRUE(hitDistances(t, Ray{{0.9, 5, 0.9}, {0, -1, 0}}).empty());
    EXPECT_FALSE(inside(t, {0, -0.1, 0}));
}

TEST(SmoothTriangle, InterpolatesTheNormals) {
    const SceneObject t = object(SmoothTriangle{{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1)},
                                                {glm::dvec3(0, 1, 0), glm::dvec3(1, 1, 0), glm::dvec3(0, 1, 0)}});
    const auto hit = nearestHit(t, Ray{{0.5, 5, 0}, {0, -1, 0}}, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    expectVec(hit->normal, glm::normalize(glm::dvec3(0.5, 1, 0)));
}

TEST(Polygon, OutlineWithAHole) {
    // A square with a square hole: the even-odd rule leaves the hole open.
    Polygon p;
    p.points = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}, {0, 0, 0},
                {1, 1, 0}, {3, 1, 0}, {3, 3, 0}, {1, 3, 0}, {1, 1, 0}};
    const SceneObject o = object(p);
    EXPECT_EQ(hitDistances(o, Ray{{0.5, 0.5, -5}, {0, 0, 1}}).size(), 1u);
    EXPECT_TRUE(hitDistances(o, Ray{{2, 2, -5}, {0, 0, 1}}).empty());
    EXPECT_TRUE(hitDistances(o, Ray{{5, 2, -5}, {0, 0, 1}}).empty());
}

TEST(Quadric, AnEllipsoid) {
    const SceneObject q = object(Quadric{{1, 4, 1}, {0, 0, 0}, {0, 0, 0}, -1});
    const auto d = hitDistances(q, Ray{{0, -5, 0}, {0, 1, 0}});
    ASSERT_EQ(d.size(), 2u);
    EXPECT_NEAR(d[0], 4.5, 1e-12);
    EXPECT_TRUE(inside(q, {0, 0.4, 0}));
    EXPECT_FALSE(inside(q, {0, 0.6, 0}));
}

TEST(Mesh, EveryTriangleAndTheInsideVector) {
    auto data = std::make_shared<MeshData>();
    data->vertices = {{-1, 0, -1}, {1, 0, -1}, {0, 0, 1}, {-1, 1, -1}, {1, 1, -1}, {0, 1, 1}};
    MeshTriangle a, b;
    a.vertices = {0, 1, 2};
    b.vertices = {3, 4, 5};
    data->triangles = {a, b};
    Mesh mesh;
    mesh.data = data;
    EXPECT_EQ(hitDistances(object(mesh), Ray{{0, 5, 0}, {0, -1, 0}}).size(), 2u);
    EXPECT_FALSE(inside(object(mesh), {0, 0.5, 0}));  // no inside_vector: no inside
    mesh.insideVector = glm::dvec3(0, 1, 0);
    EXPECT_TRUE(inside(object(mesh), {0, 0.5, 0}));  // one crossing upward
    EXPECT_FALSE(inside(object(mesh), {0, 1.5, 0}));
}

TEST(Csg, UnionMergeIntersectionDifference) {
    const SceneObject a = object(Sphere{{0, 0, 0}, 1}), b = object(Sphere{{0, 0, 1}, 1});
    EXPECT_EQ(hitDistances(csg(CsgKind::Union, {a, b}), kAlongZ).size(), 4u);
    const auto merged = hitDistances(csg(CsgKind::Merge, {a, b}), kAlongZ);
    ASSERT_EQ(merged.size(), 2u);
    EXPECT_NEAR(merged[0], 4, 1e-12);
    EXPECT_NEAR(merged[1], 7, 1e-12);
    const auto both = hitDistances(csg(CsgKind::Intersection, {a, b}), kAlongZ);
    ASSERT_EQ(both.size(), 2u);
    EXPECT_NEAR(both[0], 5, 1e-12);
    EXPECT_NEAR(both[1], 6, 1e-12);
    const SceneObject cut = csg(CsgKind::Difference, {a, b});
    const auto hit = nearestHit(cut, kAlongZ, 1e-9, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4, 1e-12);
    const auto all = hitDistances(cut, kAlongZ);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_NEAR(all[1], 5, 1e-12);  // where the second sphere begins
    EXPECT_TRUE(inside(cut, {0, 0, -0.5}));
    EXPECT_FALSE(inside(cut, {0, 0, 0.5}));
}

// POV-Ray inverts a subtracted union into the intersection of its inverted children: the union's
// inner surfaces (where its children overlap) are gone, as in a merge. Not subtracted, they stay.
TEST(Csg, ASubtractedUnionLosesItsInnerSurfaces) {
    const SceneObject overlapping = csg(CsgKind::Union, {object(Sphere{{0, 0, -0.5}, 1}), object(Sphere{{0, 0, 0.5}, 1})});
    const Ray along{{0, 0, -5}, {0, 0, 1}};
    // The union alone: both spheres' four crossings.
    EXPECT_EQ(hitDistances(overlapping, along), (std::vector<double>{3.5, 4.5, 5.5, 6.5}));
    // Cut out of a box: only where the ray leaves the box's solid part for the hole and back.
    const SceneObject pierced = csg(CsgKind::Difference, {object(Box{{-2, -2, -2}, {2, 2, 2}}), overlapping});
    EXPECT_EQ(hitDistances(pierced, along), (std::vector<double>{3.0, 3.5, 6.5, 7.0}));
    // Inverted with `inverse`, the same.
    SceneObject inverted = overlapping;
    inverted.inverse = true;
    EXPECT_EQ(hitDistances(inverted, along), (std::vector<double>{3.5, 6.5}));
    // Inverted twice (subtracted from a subtracted difference) it stays a merge.
    const SceneObject twice = csg(CsgKind::Difference,
                                  {object(Box{{-3, -3, -3}, {3, 3, 3}}),
                                   csg(CsgKind::Difference, {object(Box{{-2, -2, -2}, {2, 2, 2}}), overlapping})});
    EXPECT_EQ(hitDistances(twice, along), (std::vector<double>{2.0, 3.0, 3.5, 6.5, 7.0, 8.0}));
}

TEST(Csg, InverseAndClipping) {
    SceneObject s = object(Sphere{{0, 0, 0}, 1});
    s.inverse = true;
    EXPECT_FALSE(inside(s, {0, 0, 0}));
    expectVec(nearestHit(s, kAlongZ, 1e-9, INFINITY)->normal, {0, 0, 1});  // faces inward
    SceneObject clipped = object(Sphere{{0, 0, 0}, 1});
    clipped.clippedBy.push_back(object(Plane{{0, 0, 1}, 0}));  // keeps z < 0
    const auto d = hitDistances(clipped, kAlongZ);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NEAR(d[0], 4, 1e-12);
    EXPECT_FALSE(inside(clipped, {0, 0, 0.5}));
}

TEST(Bounds, FollowPovRay) {
    BoundingBox b = bounds(object(Sphere{{1, 2, 3}, 2}));
    expectVec(b.minimum, {-1, 0, 1});
    expectVec(b.maximum, {3, 4, 5});
    // A turned box: the box around its turned corners.
    b = bounds(object(Box{{-1, -1, -1}, {1, 1, 1}}, Transform::rotation({0, 0, 45})));
    EXPECT_NEAR(b.maximum.x, std::sqrt(2.0), 1e-6);
    b = bounds(object(Plane{}));
    EXPECT_EQ(b.maximum.y, kUnboundedExtent);
    b = bounds(object(Cylinder{{0, 0, 0}, {1, 0, 0}, 0.5, false}));
    expectVec(b.minimum, {0, -0.5, -0.5}, 1e-6);
    expectVec(b.maximum, {1, 0.5, 0.5}, 1e-6);
    b = bounds(csg(CsgKind::Intersection, {object(Sphere{{0, 0, 0}, 1}), object(Plane{{0, 1, 0}, 0.5})}));
    EXPECT_NEAR(b.maximum.y, 0.5, 1e-6);  // an axis-aligned plane cuts an intersection's box
    EXPECT_NEAR(b.minimum.y, -1, 1e-6);
}

}  // namespace
}  // namespace povtrace

namespace povtrace {
namespace {

TEST(Renderable, PrimitivesMeshesAndCsgOfThem) {
    EXPECT_TRUE(renderable(object(Box{})));
    EXPECT_TRUE(renderable(csg(CsgKind::Difference, {object(Box{}), object(Sphere{})})));
    EXPECT_TRUE(renderable(object(Mesh{})));
    EXPECT_FALSE(renderable(csg(CsgKind::Union, {object(Box{}), object(Parametric{})})));
    EXPECT_TRUE(fullyIntersectable(object(Mesh{})));
}

// ---------------------------------------------------------------------------------------------------
// Corner weights: a mesh face's three textures, weighed as POV-Ray's Determine_Textures weighs them.

TEST(CornerWeights, ACornerCountsAloneAtItself) {
    const glm::dvec3 a(0, 0, 0), b(2, 0, 0), c(0, 3, 1);
    const auto w = cornerWeights(a, a, b, c);
    EXPECT_FLOAT_EQ(w[0], 1.0f);
    EXPECT_FLOAT_EQ(w[1], 0.0f);
    EXPECT_FLOAT_EQ(w[2], 0.0f);
}

TEST(CornerWeights, TheCentroidWeighsAllAlike) {
    const glm::dvec3 a(1, 0, 0), b(0, 2, 0), c(0, 0, 3);
    const auto w = cornerWeights((a + b + c) / 3.0, a, b, c);
    for (float weight : w) EXPECT_NEAR(weight, 1.0f / 3.0f, 1e-6);
}

TEST(CornerWeights, AreBarycentricInsideTheTriangle) {
    const glm::dvec3 a(-1, 0.5, 2), b(3, 1, -1), c(0.5, 4, 0);
    const double u = 0.2, v = 0.3;  // the point's barycentric coordinates for b and c
    const glm::dvec3 point = (1 - u - v) * a + u * b + v * c;
    const auto w = cornerWeights(point, a, b, c);
    EXPECT_NEAR(w[0], 1 - u - v, 1e-6);
    EXPECT_NEAR(w[1], u, 1e-6);
    EXPECT_NEAR(w[2], v, 1e-6);
}

TEST(CornerWeights, AFlatTriangleGivesEveryCornerItsShare) {
    // All determinants vanish: each fraction is 0, so each corner weighs 1 before normalising.
    const glm::dvec3 a(0, 0, 0);
    const auto w = cornerWeights(a, a, a, a);
    for (float weight : w) EXPECT_FLOAT_EQ(weight, 1.0f / 3.0f);
}

}  // namespace
}  // namespace povtrace
