// Smooth triangles' corner normals as POV-Ray keeps them: unit vectors (so a long normal does not
// outweigh a short one in the blend across the triangle), and a zero mesh2 normal made <1, 0, 0>;
// a lone smooth triangle whose normals disagree about its side is degenerate.
#include "geometry/shape_hits.h"
#include "parser/parser.h"

#include "tests/scene_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace povtrace {
namespace {

Scene parse(const std::string& text) { return parseSceneText(text).scene; }

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-12);
    EXPECT_NEAR(actual.y, expected.y, 1e-12);
    EXPECT_NEAR(actual.z, expected.z, 1e-12);
}

const double kThird = 1.0 / std::sqrt(3.0);

TEST(SmoothTriangleNormals, StandAloneCornersAreUnitNormals) {
    const Scene scene = parse("smooth_triangle { <0,0,0>, <-3,-3,-3>, <1,0,0>, <0,0,-2>, <0,1,0>, <0,0,-1> }");
    ASSERT_EQ(scene.objects.size(), 1u);
    const auto& triangle = std::get<SmoothTriangle>(scene.objects[0].shape);
    expectNear(triangle.normals[0], glm::dvec3(-kThird));
    expectNear(triangle.normals[1], {0, 0, -1});
    expectNear(triangle.normals[2], {0, 0, -1});
}

TEST(SmoothTriangleNormals, MeshCornersAreUnitNormals) {
    const Scene scene = parse("mesh { smooth_triangle { <0,0,0>, <0,4,0>, <1,0,0>, <0,0,-2>, <0,1,0>, <0,0,-1> } }");
    ASSERT_EQ(scene.objects.size(), 1u);
    const MeshData& data = *std::get<Mesh>(scene.objects[0].shape).data;
    ASSERT_EQ(data.normals.size(), 3u);
    expectNear(data.normals[0], {0, 1, 0});
    expectNear(data.normals[1], {0, 0, -1});
}

TEST(SmoothTriangleNormals, Mesh2NormalsAreUnitAndNeverZero) {
    const Scene scene = parse(
        "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
        "  normal_vectors { 3, <-1,-1,-1>, <0,0,-5>, <0,0,0> }\n"
        "  face_indices { 1, <0,1,2> } normal_indices { 1, <0,1,2> } }");
    ASSERT_EQ(scene.objects.size(), 1u);
    const MeshData& data = *std::get<Mesh>(scene.objects[0].shape).data;
    ASSERT_EQ(data.normals.size(), 3u);
    expectNear(data.normals[0], glm::dvec3(-kThird));
    expectNear(data.normals[1], {0, 0, -1});
    expectNear(data.normals[2], {1, 0, 0});
}

TEST(SmoothTriangleNormals, CornerNormalsOnBothSidesOfTheFaceMakeItDegenerate) {
    // The face of (0,0,0), (1,0,0), (0,1,0) faces along z (either sign: only agreement counts).
    SmoothTriangle triangle;
    triangle.corners = {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};
    triangle.normals = {glm::dvec3(0, 0, -1), glm::dvec3(0.5, 0, -1), glm::dvec3(0, 0.5, -1)};
    EXPECT_TRUE(cornerNormalsAgree(triangle));
    triangle.normals[2] = {0, 1, 0.1};  // across the face
    EXPECT_FALSE(cornerNormalsAgree(triangle));
    triangle.normals[2] = {0, 1, 0};  // in the face's plane: on neither side
    EXPECT_FALSE(cornerNormalsAgree(triangle));
    std::vector<LocalHit> hits;
    shapeHits(triangle, Ray{{0.2, 0.2, -1}, {0, 0, 1}}, 1e-6, 1e9, hits);
    EXPECT_TRUE(hits.empty());
}

}  // namespace
}  // namespace povtrace
