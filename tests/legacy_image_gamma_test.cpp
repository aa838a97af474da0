// A scene before 3.7 that sets assumed_gamma (POV-Ray's AssumedGamma36 mode) takes an image that
// names no gamma as already in the working gamma; one that names its gamma is converted as in 3.7.

#include "render/gamma.h"
#include "texture/image_lookup.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

Scene sceneOf(double version, std::optional<double> assumedGamma) {
    Scene scene;
    scene.languageVersion = version;
    scene.globals.assumedGamma = assumedGamma;
    return scene;
}

TEST(LegacyImageGamma, OnlyOldScenesThatSetAssumedGammaTakeImagesAsTheyAre) {
    EXPECT_TRUE(gammaPolicy(sceneOf(3.6, 2.2)).imagesInWorkingGamma);
    EXPECT_FALSE(gammaPolicy(sceneOf(3.7, 2.2)).imagesInWorkingGamma);
    EXPECT_FALSE(gammaPolicy(sceneOf(3.6, std::nullopt)).enabled);  // no gamma handling at all
}

// A one-pixel PNG of grey 0.5, looked up with working gamma 2.2.
double greyOf(std::optional<double> fileGamma, bool imagesInWorkingGamma) {
    ImageMap image;
    image.fileType = "png";
    auto picture = std::make_shared<Image>(1, 1);
    picture->at(0, 0) = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    image.picture = picture;
    image.gamma = fileGamma;
    LookupSettings settings;
    settings.workingGamma = 2.2;
    settings.imagesInWorkingGamma = imagesInWorkingGamma;
    return imageColor(image, {0.5, 0.5, 0}, settings)->rgb.g;
}

TEST(LegacyImageGamma, AnImageWithoutGammaKeepsItsValues) {
    EXPECT_NEAR(greyOf(std::nullopt, true), 0.5, 1e-7);
    // In 3.7 the PNG is sRGB: 0.5 is linear ((0.5 + 0.055) / 1.055)^2.4, then encoded for gamma 2.2.
    EXPECT_NEAR(greyOf(std::nullopt, false), std::pow(std::pow(0.555 / 1.055, 2.4), 1 / 2.2), 1e-7);
}

TEST(LegacyImageGamma, AnImageThatNamesItsGammaIsConverted) {
    EXPECT_NEAR(greyOf(2.0, true), std::pow(0.25, 1 / 2.2), 1e-7);
}

}  // namespace
}  // namespace povtrace
