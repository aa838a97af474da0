// CSG children's boxes: a child the ray cannot meet is not tested, and skipping it changes no hit.

#include "geometry/csg_child_boxes.h"
#include "geometry/intersect.h"
#include "geometry/statistics.h"
#include "tests/scene_objects.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace povtrace {
namespace {

SceneObject inverted(SceneObject o) {
    o.inverse = true;
    return o;
}

// A CSG with its children's boxes, as the parser leaves one placed in the scene.
SceneObject boxedCsg(CsgKind kind, std::vector<SceneObject> children) {
    SceneObject o = csg(kind, std::move(children));
    boxCsgChildren(o);
    return o;
}

std::uint64_t sphereTests() { return collectStatistics().shapeTests[Shape(Sphere{}).index()]; }

TEST(CsgChildBoxes, ChildTheRayCannotMeetIsNotTested) {
    const SceneObject pair = boxedCsg(CsgKind::Union, {object(Sphere{{0, 0, 0}, 1}), object(Sphere{{10, 0, 0}, 1})});
    const Ray ray{{0, 0, -5}, {0, 0, 1}};
    resetStatistics();
    const auto hit = nearestHit(pair, ray, 1e-6, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->distance, 4.0);
    EXPECT_EQ(sphereTests(), 1u);  // the sphere at x = 10 lies off the ray
    std::vector<SurfaceHit> hits;
    allHits(pair, ray, 1e-6, INFINITY, hits);
    EXPECT_EQ(hits.size(), 2u);
    EXPECT_EQ(sphereTests(), 2u);
}

TEST(CsgChildBoxes, ChildBeyondTheNearestHitIsNotTested) {
    // Along z the second sphere lies behind the first: its hits cannot be the nearest.
    const SceneObject row = boxedCsg(CsgKind::Union, {object(Sphere{{0, 0, 0}, 1}), object(Sphere{{0, 0, 10}, 1})});
    resetStatistics();
    const auto hit = nearestHit(row, Ray{{0, 0, -5}, {0, 0, 1}}, 1e-6, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->distance, 4.0);
    EXPECT_EQ(sphereTests(), 1u);
}

TEST(CsgChildBoxes, HitOnTheBoxFaceIsKept) {
    // 0.7 is a little more than its nearest float, so bounds() puts the face at x = 0.69999998: the
    // child's box must be grown back past it, or the ray grazing the face x = 0.7 would skip the box.
    const SceneObject pair =
        boxedCsg(CsgKind::Union, {object(Box{{0, 0, 0}, {0.7, 1, 1}}), object(Sphere{{10, 0, 0}, 1})});
    const CsgChildBox& box = std::get<Csg>(pair.shape).childBoxes[0];
    ASSERT_TRUE(box.bounded);
    EXPECT_GE(box.maximum.x, 0.7);
    const Ray grazing{{0.7, 0.5, -5}, {0, 0, 1}};
    std::vector<SurfaceHit> hits;
    allHits(pair, grazing, 1e-6, INFINITY, hits);
    ASSERT_EQ(hits.size(), 2u);
    const auto hit = nearestHit(pair, grazing, 1e-6, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->distance, 5.0);
}

TEST(CsgChildBoxes, InverseChildIsAlwaysTested) {
    const SceneObject pair =
        boxedCsg(CsgKind::Intersection, {object(Sphere{{0, 0, 0}, 1}), inverted(object(Sphere{{10, 0, 0}, 1}))});
    EXPECT_TRUE(std::get<Csg>(pair.shape).childBoxes[0].bounded);
    EXPECT_FALSE(std::get<Csg>(pair.shape).childBoxes[1].bounded);
    resetStatistics();
    const auto hit = nearestHit(pair, Ray{{0, 0, -5}, {0, 0, 1}}, 1e-6, INFINITY);
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->distance, 4.0);
    EXPECT_EQ(sphereTests(), 2u);
}

TEST(CsgChildBoxes, NoBoxWhereItMayMissHits) {
    // A difference keeps its subtracted surfaces inside its first child: an inverse first child's
    // inside is unbounded, and so are the kept surfaces.
    const SceneObject outside =
        boxedCsg(CsgKind::Difference, {inverted(object(Sphere{{0, 0, 0}, 1})), object(Box{{2, 2, 2}, {3, 3, 3}})});
    EXPECT_FALSE(csgChildBox(outside).bounded);
    // A disc's inside is a half-space, so an intersection with one is not held by the boxes.
    const SceneObject cut = boxedCsg(CsgKind::Intersection, {object(Disc{}), object(Box{{-5, -5, -5}, {5, 5, 5}})});
    EXPECT_FALSE(csgChildBox(cut).bounded);
    EXPECT_FALSE(csgChildBox(object(Plane{})).bounded);
    EXPECT_FALSE(csgChildBox(object(Torus{})).bounded);  // not among the shapes known to be held
    const SceneObject held = boxedCsg(CsgKind::Difference, {object(Sphere{{0, 0, 0}, 1}), object(Box{{0, 0, 0}, {3, 3, 3}})});
    const CsgChildBox box = csgChildBox(held);
    ASSERT_TRUE(box.bounded);
    EXPECT_NEAR(box.maximum.x, 1.0, 1e-5);
    EXPECT_GE(box.maximum.x, 1.0);
}

TEST(CsgChildBoxes, SameHitsWithAndWithoutBoxes) {
    const Transform turned = Transform::rotation({30, 40, 10});
    Cylinder cx{{-2, 0, 0}, {2, 0, 0}, 0.4};
    std::vector<SceneObject> objects;
    objects.push_back(boxedCsg(CsgKind::Difference,
                          {boxedCsg(CsgKind::Intersection, {object(Box{{-1, -1, -1}, {1, 1, 1}}), object(Sphere{{0, 0, 0}, 1.35}),
                                                       object(cx, turned)}),
                           boxedCsg(CsgKind::Union, {object(Sphere{{0.9, 0.9, 0.9}, 0.3}), object(Cone{{0, -2, 0}, 0.5, {0, 2, 0}, 0.1})}),
                           inverted(object(Sphere{{0, 0, 0}, 1.3}))}));
    objects.push_back(boxedCsg(CsgKind::Merge, {object(Sphere{{-0.5, 0, 0}, 0.8}), object(Box{{0, -0.5, -0.5}, {1.5, 0.5, 0.5}}, turned),
                                           object(Plane{{0, 1, 0}, -0.9})}));
    int hits = 0;
    for (SceneObject& boxed : objects) {
        SceneObject plain = boxed;
        auto clear = [](const auto& self, SceneObject& o) -> void {
            if (auto* c = std::get_if<Csg>(&o.shape)) {
                c->childBoxes.clear();
                for (SceneObject& child : c->children) self(self, child);
            }
        };
        clear(clear, plain);
        for (int i = 0; i < 300; ++i) {
            const double a = i * 2.399963, b = std::acos(1 - 2 * (i + 0.5) / 300);
            const glm::dvec3 from = 4.0 * glm::dvec3(std::sin(b) * std::cos(a), std::cos(b), std::sin(b) * std::sin(a));
            const glm::dvec3 to(0.9 * std::sin(i * 1.3), 0.9 * std::cos(i * 0.7), 0.9 * std::sin(i * 2.1));
            const Ray ray{from, to - from};
            const auto expected = nearestHit(plain, ray, 1e-6, INFINITY);
            const auto found = nearestHit(boxed, ray, 1e-6, INFINITY);
            ASSERT_EQ(bool(found), bool(expected)) << "ray " << i;
            std::vector<SurfaceHit> listed, expectedList;
            allHits(boxed, ray, 1e-6, INFINITY, listed);
            allHits(plain, ray, 1e-6, INFINITY, expectedList);
            EXPECT_EQ(listed.size(), expectedList.size()) << "ray " << i;
            if (!found) continue;
            ++hits;
            EXPECT_EQ(found->distance, expected->distance) << "ray " << i;
            EXPECT_EQ(found->normal, expected->normal) << "ray " << i;
            // Children are compared by position: the copies differ.
            EXPECT_EQ(found->localPoint, expected->localPoint) << "ray " << i;
        }
    }
    EXPECT_GT(hits, 200);
}

}  // namespace
}  // namespace povtrace
