// The nearest hit of a CSG, searched child by child without listing every hit: the same hit, to the
// last bit, as the nearest of allHits' list (the first of the nearest where several tie).

#include "geometry/intersect.h"
#include "tests/scene_objects.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace povtrace {
namespace {

// The first of the nearest in allHits' list, as nearestHit used to take it.
std::optional<SurfaceHit> nearestListed(const SceneObject& o, const Ray& ray) {
    std::vector<SurfaceHit> hits;
    allHits(o, ray, 1e-6, INFINITY, hits);
    if (hits.empty()) return std::nullopt;
    return *std::min_element(hits.begin(), hits.end(),
                             [](const SurfaceHit& a, const SurfaceHit& b) { return a.distance < b.distance; });
}

TEST(CsgNearest, SubtractedSurfaceFacesOutOfTheDifference) {
    // The box's face at z = -1 lies inside the subtracted sphere; the nearest surface kept is the
    // sphere's far side at z = -0.5, 4.5 along the ray, its normal turned to face the ray.
    const SceneObject cut =
        csg(CsgKind::Difference, {object(Box{{-1, -1, -1}, {1, 1, 1}}), object(Sphere{{0, 0, -1}, 0.5})});
    const auto hit = nearestHit(cut, Ray{{0, 0, -5}, {0, 0, 1}}, 1e-6, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->distance, 4.5);
    EXPECT_EQ(hit->normal, glm::dvec3(0, 0, -1));
    EXPECT_EQ(hit->object, &std::get<Csg>(cut.shape).children[1]);
    EXPECT_EQ(hit->localPoint, glm::dvec3(0, 0, -0.5));
}

TEST(CsgNearest, OfHitsAtOneDistanceTheFirstChildsWins) {
    // Two equal boxes: each child's face at z = -1 is kept (on the other's surface counts as inside).
    const SceneObject both =
        csg(CsgKind::Intersection, {object(Box{{-1, -1, -1}, {1, 1, 1}}), object(Box{{-1, -1, -1}, {1, 1, 1}})});
    const auto hit = nearestHit(both, Ray{{0, 0, -5}, {0, 0, 1}}, 1e-6, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->distance, 4.0);
    EXPECT_EQ(hit->object, &std::get<Csg>(both.shape).children[0]);
}

TEST(CsgNearest, NothingWhereEveryHitIsCutAway) {
    // A ray down the hole drilled through a box meets only surfaces that are cut away.
    Cylinder drill;
    drill.base = {0, 0, -2};
    drill.cap = {0, 0, 2};
    drill.radius = 0.5;
    const SceneObject drilled = csg(CsgKind::Difference, {object(Box{{-1, -1, -1}, {1, 1, 1}}), object(drill)});
    EXPECT_FALSE(nearestHit(drilled, Ray{{0, 0, -5}, {0, 0, 1}}, 1e-6, INFINITY));
    EXPECT_FALSE(nearestListed(drilled, Ray{{0, 0, -5}, {0, 0, 1}}));
}

// Nested CSG of every kind, inverted, clipped and moved, against rays in many directions.
std::vector<SceneObject> testObjects() {
    const Transform turned = Transform::rotation({17, 29, 5}).then(Transform::translation({0.1, -0.2, 0.05}));
    Cylinder cx, cy;
    cx.base = {-2, 0, 0}, cx.cap = {2, 0, 0}, cx.radius = 0.45;
    cy.base = {0, -2, 0}, cy.cap = {0, 2, 0}, cy.radius = 0.6;
    std::vector<SceneObject> objects;
    // deep_csg's block, smaller.
    objects.push_back(csg(
        CsgKind::Difference,
        {csg(CsgKind::Intersection, {object(Box{{-1, -1, -1}, {1, 1, 1}}), object(Sphere{{0, 0, 0}, 1.35}),
                                     csg(CsgKind::Merge, {object(cx), object(cy)})}),
         csg(CsgKind::Union, {object(cx, Transform::scaling({1, 0.5, 0.5})), object(Sphere{{0.9, 0.9, 0.9}, 0.3})})},
        turned));
    // An inverted union inside an intersection (it loses its inner surfaces), and a plane.
    SceneObject inverted = csg(CsgKind::Union, {object(Sphere{{0, 0, 0}, 0.8}), object(Sphere{{0.5, 0, 0}, 0.8})});
    inverted.inverse = true;
    Plane floor;
    floor.normal = {0, 1, 0};
    floor.distance = 0.3;
    objects.push_back(csg(CsgKind::Intersection, {object(Sphere{{0, 0, 0}, 1.5}), inverted, object(floor)}));
    // A clipped merge and a bounded difference.
    SceneObject clipped = csg(CsgKind::Merge, {object(Sphere{{0, 0, 0}, 1}), object(Box{{0, -0.5, -0.5}, {1.5, 0.5, 0.5}})});
    clipped.clippedBy.push_back(object(Box{{-2, -2, -2}, {2, 0.4, 2}}));
    objects.push_back(clipped);
    SceneObject bounded = csg(CsgKind::Difference, {object(Box{{-1, -1, -1}, {1, 1, 1}}), object(Sphere{{1, 1, 1}, 1})});
    bounded.boundedBy.push_back(object(Sphere{{0, 0, 0}, 1.8}));
    objects.push_back(bounded);
    // Coincident surfaces: ties between children.
    objects.push_back(csg(CsgKind::Intersection,
                          {object(Box{{-1, -1, -1}, {1, 1, 1}}), object(Box{{-1, -1, -1}, {1, 1, 1}}, turned),
                           object(Box{{-1, -1, -1}, {1, 1, 1}})}));
    return objects;
}

TEST(CsgNearest, SameHitAsTheNearestOfEveryHit) {
    int hits = 0, misses = 0;
    for (const SceneObject& o : testObjects()) {
        for (int i = 0; i < 400; ++i) {
            // Origins on a sphere of radius 4 and inside the objects, aimed across them.
            const double a = i * 2.399963, b = std::acos(1 - 2 * (i + 0.5) / 400);
            const glm::dvec3 from = (i % 5 == 0 ? 0.3 : 4.0) *
                                    glm::dvec3(std::sin(b) * std::cos(a), std::cos(b), std::sin(b) * std::sin(a));
            const glm::dvec3 to(0.37 * std::sin(i * 1.3), 0.41 * std::cos(i * 0.7), 0.29 * std::sin(i * 2.1));
            const Ray ray{from, to - from};
            const auto expected = nearestListed(o, ray);
            const auto found = nearestHit(o, ray, 1e-6, INFINITY);
            ASSERT_EQ(bool(found), bool(expected)) << "ray " << i;
            if (!found) {
                ++misses;
                continue;
            }
            ++hits;
            EXPECT_EQ(found->distance, expected->distance) << "ray " << i;
            EXPECT_EQ(found->normal, expected->normal) << "ray " << i;
            EXPECT_EQ(found->object, expected->object) << "ray " << i;
            EXPECT_EQ(found->localPoint, expected->localPoint) << "ray " << i;
        }
    }
    // The rays must try both.
    EXPECT_GT(hits, 500);
    EXPECT_GT(misses, 50);
}

}  // namespace
}  // namespace povtrace
