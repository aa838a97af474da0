// camera { normal { ... } }: each ray's direction bent as a surface normal, the pattern looked up at
// the ray's screen position.

#include "parser/parser.h"
#include "render/camera_rays.h"

#include "tests/scene_text.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <string>

namespace povtrace {
namespace {

ParseResult parse(const std::string& text) { return parseSceneText(text); }

TEST(CameraNormal, IsParsedAndRenderedWithoutAWarning) {
    const ParseResult result = parse("camera { location 0 look_at z normal { quilted 0.5 scale 2 } }");
    ASSERT_TRUE(result.scene.camera.normal.has_value());
    EXPECT_EQ(result.scene.camera.normal->pattern.kind, PatternKind::Quilted);
    EXPECT_DOUBLE_EQ(result.scene.camera.normal->amount, 0.5);
    EXPECT_TRUE(result.warnings.empty());
}

TEST(CameraNormal, OnOtherProjectionsIsReportedAsNotRenderedYet) {
    EXPECT_EQ(parse("camera { fisheye location 0 look_at z normal { bumps } }").warnings.size(), 1u);
}

TEST(CameraNormal, BendsTheRayAtItsScreenPosition) {
    // Position (2.5, 1) of a 4 x 2 picture is the screen point (0.25, -0.25, 0). Quilted's offset
    // there from its unit cube's centre is (-0.25, 0.25, -0.5); the ray, (0.25, -0.25, 1)
    // normalised, gains 2 * curve(|offset|) * offset before normalising again.
    Camera camera;
    camera.location = glm::dvec3(0.0);
    camera.direction = {0, 0, 1};
    camera.right = {1, 0, 0};
    camera.up = {0, 1, 0};
    Normal normal;
    normal.pattern = makePattern(PatternKind::Quilted);
    normal.amount = 2.0;
    camera.normal = normal;
    const CameraRays rays(camera);
    const std::optional<Ray> ray = rays(2.5, 1.0, 4, 2);
    ASSERT_TRUE(ray.has_value());
    const glm::dvec3 straight = glm::normalize(glm::dvec3(0.25, -0.25, 1));
    const glm::dvec3 offset(-0.25, 0.25, -0.5);  // in the cube [0,1) x [-1,0) x [0,1)
    const double length = glm::length(offset);
    const double t = length, curve = (t * t * t + 3 * t * (1 - t) * (1 - t) + 3 * t * t * (1 - t)) * 1.154700538;
    const glm::dvec3 expected = glm::normalize(straight + 2.0 * curve * offset);
    EXPECT_NEAR(ray->direction.x, expected.x, 1e-9);
    EXPECT_NEAR(ray->direction.y, expected.y, 1e-9);
    EXPECT_NEAR(ray->direction.z, expected.z, 1e-9);
}

}  // namespace
}  // namespace povtrace
