// The isosurface against the shapes it can stand for: x*x + y*y + z*z - 1 and f_sphere are the unit
// sphere, whose hits and normals are known by hand. The halving search finds a crossing to within
// `accuracy`, past the surface, so the distances are checked to that.

#include "geometry/intersect.h"
#include "geometry/shape_hits.h"
#include "scene/function.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>

namespace povtrace {
namespace {

// x*x + y*y + z*z - 1
std::shared_ptr<const Function> sphereField() {
    Function::Builder b({"x", "y", "z"});
    for (int i = 0; i < 3; ++i) {
        b.emit(FunctionOp::Parameter, i);
        b.emit(FunctionOp::Square);
        if (i > 0) b.emit(FunctionOp::Add);
    }
    b.emit(FunctionOp::AddConstant, 0, 0, -1.0);
    return b.finish();
}

// f_sphere(x, y, z, radius): internal function 61, the distance from the origin less the radius.
std::shared_ptr<const Function> internalSphere(double radius) {
    Function::Builder b({"x", "y", "z"});
    for (int i = 0; i < 3; ++i) b.emit(FunctionOp::Parameter, i);
    b.emit(FunctionOp::Constant, 0, 0, radius);
    b.emit(FunctionOp::Call, b.addCall(Function::internal(61)));
    return b.finish();
}

SceneObject isosurface(std::shared_ptr<const Function> f, double halfSize, double maxGradient, int maxTrace = 1,
                       bool open = false) {
    Isosurface iso;
    iso.function = std::move(f);
    iso.containedBy.corner1 = glm::dvec3(-halfSize);
    iso.containedBy.corner2 = glm::dvec3(halfSize);
    iso.maxGradient = maxGradient;
    iso.maxTrace = maxTrace;
    iso.open = open;
    SceneObject o;
    o.shape = iso;
    return o;
}

std::vector<SurfaceHit> sortedHits(const SceneObject& o, const Ray& ray) {
    std::vector<SurfaceHit> hits;
    allHits(o, ray, 1e-6, INFINITY, hits);
    std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.distance < b.distance; });
    return hits;
}

void expectDirection(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance) {
    const glm::dvec3 unit = glm::normalize(actual);
    EXPECT_NEAR(unit.x, expected.x, tolerance);
    EXPECT_NEAR(unit.y, expected.y, tolerance);
    EXPECT_NEAR(unit.z, expected.z, tolerance);
}

const Ray kAlongZ{{0, 0, -5}, {0, 0, 1}};
constexpr double kAccuracy = 0.001;

TEST(Isosurface, IsDrawnOnceItHasAFunction) {
    EXPECT_TRUE(hasSurface(isosurface(sphereField(), 2, 8).shape));
    EXPECT_FALSE(hasSurface(Shape(Isosurface{})));
}

TEST(Isosurface, SphereFieldMeetsTheRayWhereTheSphereDoes) {
    const auto hits = sortedHits(isosurface(sphereField(), 2, 8), kAlongZ);
    // max_trace 1: the first crossing only.
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_GE(hits[0].distance, 4.0);
    EXPECT_LE(hits[0].distance, 4.0 + kAccuracy);
    expectDirection(hits[0].normal, {0, 0, -1}, 1e-3);
}

TEST(Isosurface, MaxTraceFindsTheWayOutToo) {
    const auto hits = sortedHits(isosurface(sphereField(), 2, 8, 10), kAlongZ);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_NEAR(hits[1].distance, 6.0, kAccuracy);
    expectDirection(hits[1].normal, {0, 0, 1}, 1e-3);
}

TEST(Isosurface, NormalIsTheGradientOffAxis) {
    // Aimed at the point (0.6, 0.8, 0) of the sphere from straight below it... along y.
    const Ray up{{0.6, -5, 0}, {0, 1, 0}};
    const auto hits = sortedHits(isosurface(sphereField(), 2, 8), up);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 5 - 0.8, kAccuracy);
    expectDirection(hits[0].normal, {0.6, -0.8, 0}, 2e-3);
}

TEST(Isosurface, MissesBesideTheSphere) {
    EXPECT_TRUE(sortedHits(isosurface(sphereField(), 2, 8), Ray{{0, 1.5, -5}, {0, 0, 1}}).empty());
    // And where the ray misses the container altogether.
    EXPECT_TRUE(sortedHits(isosurface(sphereField(), 2, 8), Ray{{0, 3, -5}, {0, 0, 1}}).empty());
}

TEST(Isosurface, InsideWhereTheFunctionIsBelowTheThresholdWithinTheContainer) {
    const SceneObject o = isosurface(sphereField(), 2, 8);
    EXPECT_TRUE(inside(o, {0, 0, 0}));
    EXPECT_TRUE(inside(o, {0.5, 0.5, 0.5}));
    EXPECT_FALSE(inside(o, {0, 0, 1.5}));
    // Below the threshold but outside a container smaller than the sphere.
    EXPECT_FALSE(inside(isosurface(sphereField(), 0.5, 8), {0, 0, 0.75}));
}

TEST(Isosurface, ClosedContainerShowsTheCutFaceOpenOneDoesNot) {
    // A sphere of radius 1.5 (threshold 1.25 on the unit field) in a box of half size 1: along
    // x = y = 0.5 the ray stays inside the sphere all through the box.
    SceneObject closed = isosurface(sphereField(), 1, 8);
    std::get<Isosurface>(closed.shape).threshold = 1.25;
    const Ray ray{{0.5, 0.5, -5}, {0, 0, 1}};
    const auto hits = sortedHits(closed, ray);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_DOUBLE_EQ(hits[0].distance, 4.0);
    expectDirection(hits[0].normal, {0, 0, -1}, 1e-12);

    SceneObject open = closed;
    std::get<Isosurface>(open.shape).open = true;
    EXPECT_TRUE(sortedHits(open, ray).empty());
}

TEST(Isosurface, RayFromInsideFindsTheWayOut) {
    const auto hits = sortedHits(isosurface(sphereField(), 2, 8), Ray{{0, 0, 0}, {1, 0, 0}});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 1.0, kAccuracy);
    expectDirection(hits[0].normal, {1, 0, 0}, 1e-3);
}

TEST(Isosurface, TooLowMaxGradientLeavesHoles) {
    // The field rises at 2 per unit near the sphere; max_gradient 0.1 lets the halving give up.
    EXPECT_TRUE(sortedHits(isosurface(sphereField(), 2, 0.1), kAlongZ).empty());
}

TEST(Isosurface, InternalSphereFunctionIsTheSphere) {
    const SceneObject o = isosurface(internalSphere(1.0), 2, 1.1);
    const auto hits = sortedHits(o, Ray{{0, 0.6, -5}, {0, 0, 1}});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_NEAR(hits[0].distance, 5 - 0.8, kAccuracy);
    expectDirection(hits[0].normal, {0, 0.6, -0.8}, 2e-3);
    EXPECT_TRUE(inside(o, {0, 0, 0.9}));
    EXPECT_FALSE(inside(o, {0, 0, 1.1}));
}

}  // namespace
}  // namespace povtrace
