// The shading formulas against values worked out by hand from POV-Ray 3.7's definitions.

#include "render/finish_terms.h"
#include "render/light_ray.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

constexpr double kTight = 1e-12;

// A surface facing -z, seen by an eye looking along +z.
const glm::dvec3 kEye{0, 0, 1};
const glm::dvec3 kNormal{0, 0, -1};

TEST(Diffuse, LambertTimesDiffuseAndOpacity) {
    Finish finish;  // diffuse 0.6, brilliance 1
    EXPECT_NEAR(diffuseTerm(finish, 0.5, false, 1.0), 0.3, kTight);
    EXPECT_NEAR(diffuseTerm(finish, 0.5, false, 0.5), 0.15, kTight);
    finish.brilliance = 2;
    EXPECT_NEAR(diffuseTerm(finish, 0.5, false, 1.0), 0.15, kTight);
}

TEST(Diffuse, BacksideUsesItsOwnAmount) {
    Finish finish;
    EXPECT_EQ(diffuseTerm(finish, -0.5, true, 1.0), 0.0);  // no `diffuse A, B` given
    finish.backsideDiffuse = 0.4;
    EXPECT_NEAR(diffuseTerm(finish, -0.5, true, 1.0), 0.2, kTight);
}

TEST(Phong, PeaksInTheMirrorDirection) {
    Finish finish;
    finish.phong = 0.8;
    finish.phongSize = 2;
    EXPECT_NEAR(phongTerm(finish, kEye, kNormal, {0, 0, -1}), 0.8, kTight);
    // 60 degrees off the mirror direction: cos = 0.5, squared.
    const glm::dvec3 sixty{std::sqrt(3.0) / 2, 0, -0.5};
    EXPECT_NEAR(phongTerm(finish, kEye, kNormal, sixty), 0.8 * 0.25, kTight);
    EXPECT_EQ(phongTerm(finish, kEye, kNormal, {0, 0, 1}), 0.0);  // light behind
}

TEST(Phong, TightHighlightsDropTheFarTail) {
    Finish finish;
    finish.phong = 1;
    finish.phongSize = 60;
    const double c = 0.0005;
    const glm::dvec3 nearlyPerpendicular{std::sqrt(1 - c * c), 0, -c};
    EXPECT_EQ(phongTerm(finish, kEye, kNormal, nearlyPerpendicular), 0.0);
    finish.phongSize = 59;
    EXPECT_GT(phongTerm(finish, kEye, kNormal, nearlyPerpendicular), 0.0);
}

TEST(Specular, HalfwayVectorToTheInverseRoughness) {
    Finish finish;
    finish.specular = 0.6;
    finish.roughness = 0.5;  // exponent 2
    EXPECT_NEAR(specularTerm(finish, kEye, kNormal, {0, 0, -1}), 0.6, kTight);
    // Light at 90 degrees: halfway is 45 degrees off the normal, cos^2 = 0.5.
    EXPECT_NEAR(specularTerm(finish, kEye, kNormal, {1, 0, 0}), 0.3, kTight);
}

TEST(Metallic, SurfaceColourHeadOnLightColourAtGrazing) {
    const glm::dvec3 gold{1.0, 0.8, 0.2}, white{1.0};
    const glm::dvec3 headOn = metallicTint(1.0, 1.0, gold, white);
    EXPECT_NEAR(headOn.g, 0.8, 1e-6);
    EXPECT_NEAR(headOn.b, 0.2, 1e-6);
    const glm::dvec3 grazing = metallicTint(1.0, 0.0, gold, white);
    EXPECT_NEAR(grazing.b, 1.0, 1e-6);
    const glm::dvec3 half = metallicTint(0.5, 1.0, gold, white);
    EXPECT_NEAR(half.b, 0.6, 1e-6);
}

TEST(Reflectivity, FalloffBlendsMinimumToMaximum) {
    Reflection r;
    r.minimum = glm::dvec3(0.1);
    r.maximum = glm::dvec3(0.5);
    const Reflectivity at = reflectivity(r, 0.25, 1.0, 1.0);
    EXPECT_NEAR(at.color.r, 0.75 * 0.5 + 0.25 * 0.1, kTight);
    EXPECT_NEAR(at.weight, 0.5, kTight);
    EXPECT_NEAR(reflectivity(r, 1.0, 1.0, 1.0).color.r, 0.1, kTight);  // head on
    EXPECT_NEAR(reflectivity(r, 0.0, 1.0, 1.0).color.r, 0.5, kTight);  // grazing
    r.falloff = 2;
    EXPECT_NEAR(reflectivity(r, 0.5, 1.0, 1.0).color.r, 0.25 * 0.5 + 0.75 * 0.1, kTight);
}

TEST(Reflectivity, FresnelOfGlassHeadOnIsFourPercent) {
    Reflection r;
    r.fresnel = true;
    r.minimum = glm::dvec3(0.0);
    r.maximum = glm::dvec3(1.0);
    const Reflectivity glass = reflectivity(r, 1.0, 1.5, 0.5);
    EXPECT_NEAR(glass.color.r, 0.04, kTight);
    EXPECT_NEAR(glass.weight, 0.5 * 0.04, kTight);
    // Inside the glass past the critical angle everything is reflected.
    EXPECT_NEAR(reflectivity(r, 0.1, 1.0 / 1.5, 1.0).color.r, 1.0, kTight);
}

TEST(Opacity, FilterAndTransmitTakeTheirShare) {
    const Color c{glm::dvec3(0.5), 0.3, 0.2};
    EXPECT_NEAR(opacity(c, 3.7), 0.5, kTight);
    EXPECT_NEAR(opacity(c, 3.6), 1.0 - (0.3 * 0.5 + 0.2), kTight);  // the old formula
    const glm::dvec3 through = transmittance(c);
    EXPECT_NEAR(through.r, 0.5 * 0.3 + 0.2, kTight);
}

TEST(InteriorFade, PowerLawAndExponential) {
    Interior interior;
    interior.fadeDistance = 2;
    interior.fadePower = 2;
    interior.fadeColor = glm::dvec3(0.0);
    EXPECT_NEAR(interiorFade(interior, 2.0, false).r, 0.5, kTight);
    interior.fadePower = 1000;
    EXPECT_NEAR(interiorFade(interior, 2.0, false).r, std::exp(-1.0), kTight);
    // With fade_power 0 POV-Ray still halves light seen through the object, but not shadow rays.
    interior.fadePower = 0;
    EXPECT_NEAR(interiorFade(interior, 2.0, false).r, 0.5, kTight);
    EXPECT_NEAR(interiorFade(interior, 2.0, true).r, 1.0, kTight);
    interior.fadeDistance = 0;
    EXPECT_NEAR(interiorFade(interior, 2.0, false).r, 1.0, kTight);
}

TEST(LightAttenuation, SpotlightConeAndFade) {
    LightSource spot;
    spot.kind = LightKind::Spotlight;
    spot.pointAt = {0, 0, 1};
    spot.radius = 30;
    spot.falloff = 45;
    auto at = [&](double degrees) {
        const glm::dvec3 p{std::sin(degrees * M_PI / 180) * 10, 0, std::cos(degrees * M_PI / 180) * 10};
        return lightAttenuation(spot, p, lightRay(spot, p));
    };
    EXPECT_NEAR(at(10), 1.0, kTight);
    EXPECT_NEAR(at(37.5), 0.5639076209057211, 1e-12);
    EXPECT_EQ(at(60), 0.0);

    LightSource point;
    point.fadeDistance = 10;
    point.fadePower = 2;
    const glm::dvec3 far{0, 0, 20};
    EXPECT_NEAR(lightAttenuation(point, far, lightRay(point, far)), 0.4, kTight);
}

TEST(LightRay, ParallelLightsShineAlongTheirAxis) {
    LightSource sun;
    sun.position = {0, 100, 0};
    sun.pointAt = {0, 0, 0};
    sun.parallel = true;
    const LightRay ray = lightRay(sun, {5, 0, 3});
    EXPECT_NEAR(ray.direction.y, 1.0, kTight);
    EXPECT_NEAR(ray.distance, 100.0, 1e-9);
}

}  // namespace
}  // namespace povtrace
