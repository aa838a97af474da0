// The parametric surface against shapes written parametrically whose hits and normals are known by
// hand: the plane z = 0 as (u, v, 0) and the unit sphere in longitude and latitude. The search's
// bounds are lowered by the accuracy and stop within it, so a hit comes a little before the surface.

#include "geometry/intersect.h"
#include "geometry/parametric_hits.h"
#include "parser/parser.h"

#include <glm/geometric.hpp>
#include "tests/scene_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace povtrace {
namespace {

Scene parse(const std::string& text) { return parseSceneText(text).scene; }

const char* kPlane =
    "parametric { function { u }, function { v }, function { 0 } <-1, -1>, <1, 1>\n"
    "  contained_by { box { <2, 2, 2>, <-2, -2, -2> } } }\n";

const char* kSphere =
    "parametric { function { cos(v) * cos(u) } function { sin(v) } function { cos(v) * sin(u) }\n"
    "  <0, -pi / 2>, <2 * pi, pi / 2> contained_by { sphere { 0, 1.1 } } max_gradient 1.5 accuracy 0.001 }\n";

std::vector<SurfaceHit> hitsOf(const SceneObject& o, const Ray& ray) {
    std::vector<SurfaceHit> hits;
    allHits(o, ray, 1e-6, INFINITY, hits);
    return hits;
}

TEST(Parametric, ThePlaneIsHitJustBeforeItFacingAlongUCrossV) {
    const Scene scene = parse(kPlane);
    ASSERT_EQ(scene.objects.size(), 1u);
    const auto& parametric = std::get<Parametric>(scene.objects[0].shape);
    ASSERT_TRUE(parametricDrawable(parametric));
    EXPECT_EQ(parametric.containedBy.corner1, glm::dvec3(-2));  // the corners put in order
    const auto hits = hitsOf(scene.objects[0], Ray{{0.3, 0.2, -5}, {0, 0, 1}});
    ASSERT_EQ(hits.size(), 1u);
    // The lowered bounds (by 0.001) and the last piece's slack (under 0.001) both bring it nearer.
    EXPECT_LT(hits[0].distance, 5.0 - 0.001);
    EXPECT_GT(hits[0].distance, 5.0 - 0.003);
    // (1, 0, 0) x (0, 1, 0): +z, whichever side the ray comes from.
    EXPECT_NEAR(hits[0].normal.z, 1.0, 1e-9);
}

TEST(Parametric, RaysOffTheDomainOrAlongThePlaneMiss) {
    const Scene scene = parse(kPlane);
    EXPECT_TRUE(hitsOf(scene.objects[0], Ray{{1.5, 0.2, -5}, {0, 0, 1}}).empty());
    EXPECT_TRUE(hitsOf(scene.objects[0], Ray{{-5, 0, 0.5}, {1, 0, 0}}).empty());
    // Starting on the plane and leaving it: the first accuracies of the ray are not looked at.
    EXPECT_TRUE(hitsOf(scene.objects[0], Ray{{0.3, 0.2, 0}, {0, 0, 1}}).empty());
}

TEST(Parametric, TheSphereIsHitWhereItsEquatorCrossesTheRay) {
    const Scene scene = parse(kSphere);
    const auto hits = hitsOf(scene.objects[0], Ray{{0, 0, -5}, {0, 0, 1}});
    ASSERT_EQ(hits.size(), 1u);  // one crossing per ray, as POV-Ray finds
    EXPECT_NEAR(hits[0].distance, 4.0, 0.005);
    EXPECT_GT(std::abs(hits[0].normal.z), 0.99);
    const auto side = hitsOf(scene.objects[0], Ray{{-5, 0.6, 0}, {1, 0, 0}});
    ASSERT_EQ(side.size(), 1u);
    EXPECT_NEAR(side[0].distance, 5.0 - 0.8, 0.005);
    const glm::dvec3 n = glm::normalize(side[0].normal);
    EXPECT_NEAR(std::abs(glm::dot(n, glm::dvec3(-0.8, 0.6, 0))), 1.0, 0.01);
    EXPECT_TRUE(hitsOf(scene.objects[0], Ray{{0, 1.05, -5}, {0, 0, 1}}).empty());
}

TEST(Parametric, HasNoInside) {
    const Scene scene = parse(kSphere);
    EXPECT_FALSE(inside(scene.objects[0], glm::dvec3(0.0)));
}

TEST(Parametric, PrecomputeTabulatesWhatTheSearchWouldWorkOut) {
    const Scene plain = parse(kSphere);
    const Scene tabulated = parse(std::string(kSphere).insert(std::string(kSphere).size() - 2, " precompute 10 x, y, z"));
    const auto& parametric = std::get<Parametric>(tabulated.objects[0].shape);
    ASSERT_TRUE(parametric.table);
    EXPECT_EQ(parametric.table->depth, 10);
    ASSERT_EQ(parametric.table->low[1].size(), 1024u);
    // y = sin(v) over the whole domain: corners at -1 and 1 less the accuracy, and a whole piece's
    // children never reach past what the slope allows.
    EXPECT_LE(parametric.table->low[1][1], -1.001);
    EXPECT_GE(parametric.table->high[1][1], 0.999);
    const Ray ray{{-5, 0.6, 0}, {1, 0, 0}};
    const auto a = hitsOf(plain.objects[0], ray), b = hitsOf(tabulated.objects[0], ray);
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_NEAR(a[0].distance, b[0].distance, 0.002);
    EXPECT_THROW(parse("parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> precompute 21 x }"),
                 SceneError);
}

}  // namespace
}  // namespace povtrace
