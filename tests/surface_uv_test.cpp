// uv_mapping: the (u, v) coordinates of surfaces, worked out by hand from POV-Ray 3.7's UVCoord
// methods, and the lookups at <u, v, 0> they feed.

#include "geometry/intersect.h"
#include "geometry/surface_uv.h"
#include "parser/parser.h"
#include "texture/normal_perturbation.h"
#include "texture/pigment_color.h"

#include "tests/scene_text.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <numbers>
#include <string>

namespace povtrace {
namespace {

Scene parse(const std::string& text) { return parseSceneText(text).scene; }

void expectUv(const glm::dvec2& uv, double u, double v) {
    EXPECT_NEAR(uv.x, u, 1e-12);
    EXPECT_NEAR(uv.y, v, 1e-12);
}

MeshData squareMesh() {
    MeshData mesh;
    mesh.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
    mesh.uvs = {{0.1, 0.2}, {0.9, 0.2}, {0.1, 0.6}};
    MeshTriangle triangle;
    triangle.vertices = {0, 1, 2};
    triangle.uvs = {0, 1, 2};
    mesh.triangles.push_back(triangle);
    return mesh;
}

TEST(SurfaceUv, MeshCornersGiveTheirUvVectors) {
    const MeshData mesh = squareMesh();
    expectUv(meshUv(mesh, mesh.triangles[0], {0, 0, 0}), 0.1, 0.2);
    expectUv(meshUv(mesh, mesh.triangles[0], {2, 0, 0}), 0.9, 0.2);
    expectUv(meshUv(mesh, mesh.triangles[0], {0, 2, 0}), 0.1, 0.6);
}

TEST(SurfaceUv, MeshInterpolatesBarycentrically) {
    // (0.5, 1) is a quarter of the way to the second corner and half way to the third.
    const MeshData mesh = squareMesh();
    expectUv(meshUv(mesh, mesh.triangles[0], {0.5, 1.0, 0}), 0.1 + 0.25 * 0.8, 0.2 + 0.5 * 0.4);
}

TEST(SurfaceUv, MeshWithoutUvVectorsGivesZero) {
    MeshData mesh = squareMesh();
    mesh.triangles[0].uvs = {-1, -1, -1};
    expectUv(meshUv(mesh, mesh.triangles[0], {0.5, 1.0, 0}), 0.0, 0.0);
}

TEST(SurfaceUv, SphereGivesLongitudeAndLatitude) {
    const Sphere sphere{{1, 2, 3}, 2.0};
    expectUv(sphereUv(sphere, {3, 2, 3}), 0.0, 0.5);    // +x: the seam, on the equator
    expectUv(sphereUv(sphere, {1, 2, 5}), 0.25, 0.5);   // +z a quarter round
    expectUv(sphereUv(sphere, {-1, 2, 3}), 0.5, 0.5);   // -x
    expectUv(sphereUv(sphere, {1, 2, 1}), 0.75, 0.5);   // -z
    expectUv(sphereUv(sphere, {1, 4, 3}), 0.0, 1.0);    // north pole
    const double s = std::sqrt(0.5);
    expectUv(sphereUv(sphere, {1 + 2 * s, 2 - 2 * s, 3}), 0.0, 0.25);  // 45 degrees south
}

TEST(SurfaceUv, BoxUnfoldsIntoACross) {
    const Box box{{-1, 0, 2}, {1, 4, 6}};
    // The point a quarter along each axis from the minimum corner, moved onto each face.
    expectUv(boxUv(box, {-1, 1, 3}), 0.25 / 4, 1.0 / 3 + 0.25 / 3);        // x minimum
    expectUv(boxUv(box, {1, 1, 3}), 0.75 - 0.25 / 4, 1.0 / 3 + 0.25 / 3);  // x maximum
    expectUv(boxUv(box, {-0.5, 0, 3}), 0.25 + 0.25 / 4, 0.25 / 3);          // y minimum
    expectUv(boxUv(box, {-0.5, 4, 3}), 0.25 + 0.25 / 4, 1.0 - 0.25 / 3);    // y maximum
    expectUv(boxUv(box, {-0.5, 1, 2}), 1.0 - 0.25 / 4, 1.0 / 3 + 0.25 / 3); // z minimum
    expectUv(boxUv(box, {-0.5, 1, 6}), 0.25 + 0.25 / 4, 1.0 / 3 + 0.25 / 3);// z maximum
}

TEST(SurfaceUv, TorusGivesTheAnglesRoundItsCircles) {
    const Torus torus{2.0, 0.5};
    expectUv(torusUv(torus, {2.5, 0, 0}), 0.5, 0.5);     // +x, outer equator
    expectUv(torusUv(torus, {0, 0, 1.5}), 0.25, 1.0);    // +z, inner equator: atan2(0, -0.5) = pi
    expectUv(torusUv(torus, {0, 0.5, -2}), 0.75, 0.75);  // -z, top of the tube
}

TEST(SurfaceUv, OtherShapesGiveTheWorldXAndY) {
    SceneObject cylinder;
    cylinder.shape = Cylinder{};
    expectUv(surfaceUv(cylinder, -1, {9, 9, 9}, {0.5, -2.5, 7}), 0.5, -2.5);
}

TEST(SurfaceUv, HitsCarryTheirPointInTheShapesOwnSpace) {
    const Scene scene = parse("sphere { 0, 1 uv_mapping pigment { rgb 1 } scale 2 translate <0, 0, 5> }");
    const SceneObject& object = scene.objects.at(0);
    const auto hit = nearestHit(object, Ray{{0, 0, 0}, {0, 0, 1}}, 1e-6, 100.0);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 3.0, 1e-9);
    EXPECT_NEAR(hit->localPoint.z, -1.0, 1e-9);  // the sphere's own space: the transformations kept
    expectUv(surfaceUv(object, hit->element, hit->localPoint, {0, 0, 3}), 0.75, 0.5);
}

TEST(SurfaceUv, UvMappedObjectsKeepTheirTexturesInPlace) {
    // Later transformations move the surface and its uv, not the texture looked up at <u, v, 0>.
    const Scene scene = parse("box { 0, 1 uv_mapping pigment { gradient x } translate <3, 0, 0> scale 2 }");
    const Pigment& pigment = scene.objects.at(0).texture->top().pigment;
    EXPECT_TRUE(pigment.pattern.warps->warps.empty());
    const Scene moved = parse("box { 0, 1 pigment { gradient x } translate <3, 0, 0> }");
    EXPECT_FALSE(moved.objects.at(0).texture->top().pigment.pattern.warps->warps.empty());
}

TEST(SurfaceUv, UvMappingPigmentLooksItsItemUpAtUv) {
    const Scene scene = parse("plane { z, 0 pigment { uv_mapping gradient x scale 0.5 } }");
    const Pigment& pigment = scene.objects.at(0).texture->top().pigment;
    ASSERT_EQ(unevaluatedPart(pigment), "");
    SurfacePoint surface;
    surface.point = {0.9, 0.9, 0};
    surface.uv = {0.2, 0.7};
    // gradient x scaled by 0.5 at u = 0.2: 0.4 of the default grey ramp, whatever the point.
    const Color c = pigmentColor(pigment, surface.point, LookupSettings{}, &surface);
    EXPECT_NEAR(c.rgb.r, 0.4, 1e-9);
    surface.uv = {0.3, 0.0};
    EXPECT_NEAR(pigmentColor(pigment, surface.point, LookupSettings{}, &surface).rgb.r, 0.6, 1e-9);
    // Without a surface there is nothing to look up.
    EXPECT_NEAR(pigmentColor(pigment, surface.point, LookupSettings{}).rgb.r, 0.0, 1e-12);
}

TEST(SurfaceUv, UvMappingNormalBendsByTheSlopeInUv) {
    const Scene scene = parse("plane { z, 0 normal { uv_mapping gradient x 0.5 } }");
    const Normal& normal = *scene.objects.at(0).texture->top().normal;
    ASSERT_EQ(unevaluatedPart(normal), "");
    SurfacePoint surface;
    surface.uv = {0.5, 0.5};
    const glm::dvec3 bent = perturbedNormal(normal, {7, 3, 0}, {0, 0, -1}, LookupSettings{}, &surface);
    // Tilted against the gradient in u, as a gradient x normal tilts at any point (see
    // normal_perturbation_test.cpp).
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.5 * 5.0 * 0.02 * 4.0 / 3.0, 0, -1));
    EXPECT_NEAR(bent.x, expected.x, 1e-7);
    EXPECT_NEAR(bent.y, 0.0, 1e-7);
    EXPECT_NEAR(bent.z, expected.z, 1e-7);
    const glm::dvec3 flat = perturbedNormal(normal, {7, 3, 0}, {0, 0, -1}, LookupSettings{});
    EXPECT_NEAR(flat.x, 0.0, 1e-12);
}

}  // namespace
}  // namespace povtrace
