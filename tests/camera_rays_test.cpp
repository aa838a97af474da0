// Primary rays of each projection, at points of the picture whose directions follow from the
// projection's definition by hand.
#include "render/camera_rays.h"

#include "scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

// A 101 x 101 picture: pixel (50, 50) is the centre (POV-Ray moves a sample by half a pixel in x
// and y and measures y against height - 1).
constexpr int kSize = 101;
constexpr double kCentreX = 50.0, kCentreY = 50.0;

Camera cameraOf(Projection projection, double angle = 0.0) {
    Camera camera;
    camera.projection = projection;
    camera.right = {1, 0, 0};
    camera.angle = angle;
    return camera;
}

// The image point whose screen coordinates are (sx, sy), each in [-0.5, 0.5], y up.
Ray rayAt(const Camera& camera, double sx, double sy) {
    const std::optional<Ray> ray = CameraRays(camera)(kCentreX + sx * kSize, kCentreY - sy * kSize, kSize, kSize);
    EXPECT_TRUE(ray.has_value());
    return ray.value_or(Ray{});
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-9);
    EXPECT_NEAR(actual.y, expected.y, 1e-9);
    EXPECT_NEAR(actual.z, expected.z, 1e-9);
}

TEST(CameraRays, EveryProjectionLooksAlongTheDirectionAtTheCentre) {
    for (Projection p : {Projection::Perspective, Projection::Orthographic, Projection::Fisheye, Projection::Omnimax,
                         Projection::UltraWideAngle, Projection::Cylinder, Projection::Spherical}) {
        SCOPED_TRACE(int(p));
        expectNear(rayAt(cameraOf(p), 0, 0).direction, {0, 0, 1});
    }
}

TEST(CameraRays, FisheyeEdgeIsHalfTheAngleOffAxisAndItsCornersSeeNothing) {
    // The circle's edge, at the right, is 90 degrees off axis for a 180 degree fisheye.
    expectNear(rayAt(cameraOf(Projection::Fisheye, 180), 0.5, 0).direction, {1, 0, 0});
    expectNear(rayAt(cameraOf(Projection::Fisheye, 180), 0, 0.25).direction, {0, std::sin(M_PI / 4), std::cos(M_PI / 4)});
    const Camera fisheye = cameraOf(Projection::Fisheye);
    EXPECT_FALSE(CameraRays(fisheye)(0, 0, kSize, kSize).has_value());
}

TEST(CameraRays, PanoramicSweepsHalfATurnAcrossThePicture) {
    expectNear(rayAt(cameraOf(Projection::Panoramic), 0, 0).direction, {0, 0, 1});
    // The left edge looks along -right... x = 0 gives longitude pi: cos(pi) * right.
    expectNear(rayAt(cameraOf(Projection::Panoramic), -0.5, 0).direction, {-1, 0, 0});
    // A quarter up is 45 degrees: tan(pi/4) = 1 along up.
    expectNear(rayAt(cameraOf(Projection::Panoramic), 0, 0.25).direction, glm::normalize(glm::dvec3(0, 1, 1)));
}

TEST(CameraRays, UltraWideAngleBendsBothAxes) {
    const double a = M_PI / 4;  // a quarter of the picture at 180 degrees
    const glm::dvec3 expected(std::sin(a), 0, std::cos(a));
    expectNear(rayAt(cameraOf(Projection::UltraWideAngle, 180), 0.25, 0).direction, expected);
}

TEST(CameraRays, CylinderTypesBendOneAxisAndMoveTheOriginAlongTheOther) {
    Camera camera = cameraOf(Projection::Cylinder, 180);
    camera.up = {0, 2, 0};
    camera.cylinderType = 1;
    expectNear(rayAt(camera, 0.5, 0).direction, {1, 0, 0});
    expectNear(rayAt(camera, 0, 0.5).direction, glm::normalize(glm::dvec3(0, 1, 1)));  // 0.5 * |up| = 1
    camera.cylinderType = 3;
    const Ray shifted = rayAt(camera, 0, 0.25);
    expectNear(shifted.origin, {0, 0.5, 0});
    expectNear(shifted.direction, {0, 0, 1});
    camera.cylinderType = 4;
    expectNear(rayAt(camera, 0.5, 0).origin, {0.5, 0, 0});
    expectNear(rayAt(camera, 0, 0.25).direction, glm::normalize(glm::dvec3(0, 1, 1)));
    const BoundingBox origins = CameraRays(camera).origins();
    EXPECT_NEAR(origins.maximum.x, 0.6, 1e-12);
    EXPECT_EQ(origins.maximum.y, 0.0);
}

TEST(CameraRays, SphericalCoversTheWholeSphereByDefault) {
    const Camera camera = cameraOf(Projection::Spherical);
    expectNear(rayAt(camera, 0.25, 0).direction, {1, 0, 0});   // 90 degrees around up
    expectNear(rayAt(camera, 0, 0.25).direction, {0, std::sin(M_PI / 4), std::cos(M_PI / 4)});  // 45 degrees up
    expectNear(rayAt(camera, -0.5, 0).direction, {0, 0, -1});  // behind
}

// Two triangles side by side in the plane z = 0; (c - a) x (b - a) points along +z for both.
std::shared_ptr<const SceneObject> twoFaces() {
    auto data = std::make_shared<MeshData>();
    data->vertices = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {3, 0, 0}, {3, 1, 0}, {4, 0, 0}};
    MeshTriangle left, right;
    left.vertices = {0, 1, 2};
    right.vertices = {3, 4, 5};
    data->triangles = {left, right};
    auto object = std::make_shared<SceneObject>();
    Mesh mesh;
    mesh.data = data;
    object->shape = mesh;
    object->transform = Transform::translation({0, 0, 5});
    return object;
}

TEST(CameraRays, MeshCameraLooksOutOfOneFacePerPixel) {
    Camera camera;
    camera.projection = Projection::MeshCamera;
    camera.location = {0, 0, 0.5};  // the origin moves half a unit along the face's normal
    camera.mesh.meshes = {twoFaces()};
    const CameraRays rays(camera);
    EXPECT_EQ(rays.raysPerSample(), 1);
    const std::optional<Ray> first = rays(0, 0, 2, 1);
    ASSERT_TRUE(first.has_value());
    expectNear(first->origin, {1.0 / 3, 1.0 / 3, 5.5});
    expectNear(first->direction, {0, 0, 1});
    const std::optional<Ray> second = rays(1, 0, 2, 1);
    ASSERT_TRUE(second.has_value());
    expectNear(second->origin, {10.0 / 3, 1.0 / 3, 5.5});
    // A picture with more pixels than faces: the third pixel has no face, so no ray.
    EXPECT_FALSE(rays(2, 0, 3, 1).has_value());
    // A negative direction z turns the rays around.
    camera.direction = {0, 0, -1};
    expectNear(CameraRays(camera)(0, 0, 2, 1)->direction, {0, 0, -1});
    EXPECT_TRUE(isUnbounded(rays.origins()));
}

}  // namespace
}  // namespace povtrace
