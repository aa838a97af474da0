// Focal blur: chi-square quantiles against closed forms, the lens points POV-Ray's grids give, the
// lens geometry (every ray of a pixel meets at the focal plane), and the rounds a pixel stops after.
#include "render/chi_square.h"
#include "render/focal_blur.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {
namespace {

TEST(ChiSquare, UpperQuantileAgainstClosedForms) {
    // Two degrees of freedom: P(X > x) = exp(-x / 2).
    EXPECT_NEAR(chiSquareUpperQuantile(2, 0.9), -2.0 * std::log(0.9), 1e-12);
    EXPECT_NEAR(chiSquareUpperQuantile(2, 0.5), 2.0 * std::log(2.0), 1e-12);
    // One degree: X = Z^2, so P(X > x) = erfc(sqrt(x / 2)); the median is 0.454936...
    EXPECT_NEAR(chiSquareUpperQuantile(1, 0.5), 0.4549364231195724, 1e-12);
    const double x = chiSquareUpperQuantile(1, 0.9);
    EXPECT_NEAR(std::erfc(std::sqrt(x / 2.0)), 0.9, 1e-12);
    // Many degrees, by the series and the continued fraction alike: the tail comes back.
    for (double degrees : {5.0, 36.0, 119.0})
        for (double tail : {0.1, 0.5, 0.975})
            EXPECT_NEAR(chiSquareUpperTail(degrees, chiSquareUpperQuantile(degrees, tail)), tail, 1e-12);
}

Camera blurredCamera(int samples, double aperture = 2.0) {
    Camera camera;
    camera.location = {0, 0, -5};
    camera.direction = {0, 0, 2};
    camera.up = {0, 1, 0};
    camera.right = {1.33, 0, 0};
    camera.blur.aperture = aperture;
    camera.blur.maxSamples = samples;
    camera.blur.focalDistance = 6.0;
    return camera;
}

TEST(FocalBlur, OnlyWithApertureAndSamples) {
    EXPECT_TRUE(FocalBlurLens::enabled(blurredCamera(7)));
    EXPECT_FALSE(FocalBlurLens::enabled(blurredCamera(7, 0.0)));
    EXPECT_FALSE(FocalBlurLens::enabled(blurredCamera(0)));
}

TEST(FocalBlur, LensPointsFromTheGridsThenTheDisc) {
    // 7: the hexagonal grid of 7, centre second.
    const FocalBlurLens seven(blurredCamera(7));
    ASSERT_EQ(seven.lensPoints().size(), 7u);
    EXPECT_EQ(seven.lensPoints()[1], glm::dvec2(0.0, 0.0));
    EXPECT_EQ(seven.lensPoints()[2], glm::dvec2(0.288675, 0.0));
    // 3: the square grid's first three.
    const FocalBlurLens three(blurredCamera(3));
    ASSERT_EQ(three.lensPoints().size(), 3u);
    EXPECT_EQ(three.lensPoints()[2], glm::dvec2(-0.25, -0.25));
    // 5: the square grid, then the first point of the Halton disc sequence in a free cell of the
    // 5 x 5 grid (2 ceil(sqrt(5 / pi)) + 1): index 0 is radius sqrt(0.5 / 4), angle 2 pi / 3.
    const FocalBlurLens five(blurredCamera(5));
    ASSERT_EQ(five.lensPoints().size(), 5u);
    const double r = std::sqrt(0.125), a = 2.0 * M_PI / 3.0;
    EXPECT_NEAR(five.lensPoints()[4].x, r * std::cos(a), 1e-15);
    EXPECT_NEAR(five.lensPoints()[4].y, r * std::sin(a), 1e-15);
    // Any count: all on the lens, of radius 0.5 (plus nothing).
    const FocalBlurLens many(blurredCamera(120));
    ASSERT_EQ(many.lensPoints().size(), 120u);
    for (const glm::dvec2& p : many.lensPoints()) EXPECT_LE(glm::length(p), 0.5 + 1e-6);
}

// Every ray deflected from one primary ray meets it again at the focal plane, 6 along the view.
TEST(FocalBlur, RaysMeetAtTheFocalPlane) {
    const Camera camera = blurredCamera(19);
    const FocalBlurLens lens(camera);
    const Ray primary{camera.location, glm::dvec3(0.3, -0.2, 2.0)};  // as the projection makes it
    const glm::dvec3 focus = primary.origin + primary.direction * (6.0 / 2.0);
    for (int sample = 0; sample < 19; ++sample) {
        const Ray ray = lens.deflect(primary, 40.5, 20.5, sample);
        EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-12);
        EXPECT_NEAR(ray.origin.z, camera.location.z, 1e-12);  // the lens lies square to the view
        EXPECT_LE(glm::length(ray.origin - camera.location), 1.0 + 1e-9);
        const double t = (focus.z - ray.origin.z) / ray.direction.z;
        const glm::dvec3 met = ray.origin + t * ray.direction;
        EXPECT_NEAR(met.x, focus.x, 1e-9);
        EXPECT_NEAR(met.y, focus.y, 1e-9);
    }
}

TEST(FocalBlur, SubPixelOffsetsWithinAPixelAndRepeatable) {
    const FocalBlurLens lens(blurredCamera(37));
    for (int sample = 0; sample < 37; ++sample) {
        const glm::dvec2 offset = lens.subPixelOffset(12, 34, sample);
        EXPECT_EQ(offset, lens.subPixelOffset(12, 34, sample));
        // A cell's centre in [-0.5, 0.5], moved back by up to a cell.
        EXPECT_GE(offset.x, -0.5 - 1.0 / 16);
        EXPECT_LE(offset.x, 0.5);
        EXPECT_GE(offset.y, -0.5 - 1.0 / 16);
        EXPECT_LE(offset.y, 0.5);
    }
}

// A flat picture stops at the first confidence test (after the first round of the grid of 37:
// 7 rays) unless a minimum asks for more; a changing one goes on to the full count.
TEST(FocalBlur, StopsWhenTheVarianceIsSmall) {
    Camera camera = blurredCamera(37);
    int rays = 0;
    const auto flat = [&](double, double, int) -> std::optional<glm::dvec4> {
        ++rays;
        return glm::dvec4(0.5, 0.25, 1.0, 0.0);
    };
    const glm::dvec4 c = FocalBlurLens(camera).pixel(3, 4, flat);
    EXPECT_EQ(rays, 7);
    EXPECT_EQ(c, glm::dvec4(0.5, 0.25, 1.0, 0.0));
    rays = 0;
    camera.blur.minSamples = 20;
    FocalBlurLens(camera).pixel(3, 4, flat);
    EXPECT_EQ(rays, 7 + 6 + 6 + 4);  // rounds of 7, 6, 6, 4: the first test after 20 or more
    rays = 0;
    camera.blur.minSamples = 0;
    const auto alternating = [&](double, double, int sample) -> std::optional<glm::dvec4> {
        ++rays;
        return glm::dvec4(sample % 2, 0.0, 0.0, 0.0);
    };
    const glm::dvec4 mixed = FocalBlurLens(camera).pixel(3, 4, alternating);
    EXPECT_EQ(rays, 37);
    EXPECT_NEAR(mixed.r, 18.0 / 37.0, 1e-15);
}

}  // namespace
}  // namespace povtrace
