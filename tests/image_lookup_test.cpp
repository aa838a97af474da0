// image_map's projections: which pixel of a picture each map_type gives a point, worked out by hand
// on a 4 x 2 picture whose pixels are numbered by their red value.
#include "texture/image_lookup.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

// Pixel (x, y), counted from the top-left, has red (x + 4 y) / 8.
ImageMap numberedPicture(int mapType) {
    auto picture = std::make_shared<Image>(4, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) picture->at(x, y) = glm::vec4(float(x + 4 * y) / 8, 0, 0, 1);
    ImageMap image;
    image.fileType = "ppm";  // linear values: the red channel is the pixel's number
    image.picture = picture;
    image.mapType = mapType;
    return image;
}

int pixelAt(int mapType, const glm::dvec3& point) {
    LookupSettings settings;
    const std::optional<Color> color = imageColor(numberedPicture(mapType), point, settings);
    EXPECT_TRUE(color.has_value());
    return color ? int(std::lround(color->rgb.r * 8)) : -1;
}

TEST(ImageLookup, SphericalMapTakesLongitudeAcrossAndLatitudeUp) {
    // Longitude runs from +x (0) towards +z; the top row is the northern half.
    EXPECT_EQ(pixelAt(1, {1, 0.1, 0}), 0);
    EXPECT_EQ(pixelAt(1, {0, 0.1, 1}), 1);     // a quarter turn: the second column
    EXPECT_EQ(pixelAt(1, {-1, -0.1, 0}), 6);   // half a turn, southern half: bottom row, third column
    EXPECT_EQ(pixelAt(1, {0, -0.1, -1}), 7);   // three quarters
}

TEST(ImageLookup, CylindricalMapTakesTheAngleAroundAndTheHeight) {
    EXPECT_EQ(pixelAt(2, {1, 0.75, 0.01}), 0);   // upper half of the unit height: top row
    EXPECT_EQ(pixelAt(2, {-1, 0.25, 0.01}), 5);  // lower half, just short of half a turn: second column
}

TEST(ImageLookup, TorusMapTakesTheAnglesAroundTheAxisAndTheTube) {
    // Beside the outer equator of a torus of major radius 1 the tube angle is about half a turn: just
    // below it the point falls in the bottom row, just above it in the top row.
    EXPECT_EQ(pixelAt(5, {1.5, -0.01, 0.01}), 4);
    EXPECT_EQ(pixelAt(5, {1.5, 0.01, 0.01}), 0);
}

TEST(ImageLookup, SphericalMapHasNothingAtItsCentre) {
    LookupSettings settings;
    EXPECT_FALSE(imageColor(numberedPicture(1), {0, 0, 0}, settings).has_value());
}

TEST(ImageLookup, MaterialIndexIsThePaletteIndexOrTheRedByte) {
    ImageMap image = numberedPicture(0);
    // (0.6, 0.2) falls on column 2 of the bottom row: pixel 6, red 0.75.
    EXPECT_EQ(materialIndex(image, {0.6, 0.2, 0}), int(0.75f * 255.0f));
    image.paletteIndices = std::make_shared<const std::vector<std::uint8_t>>(std::vector<std::uint8_t>{10, 11, 12, 13, 14, 15, 16, 17});
    EXPECT_EQ(materialIndex(image, {0.6, 0.2, 0}), 16);
    image.once = true;
    EXPECT_EQ(materialIndex(image, {1.5, 0.2, 0}), 0);  // off a `once` picture
}

}  // namespace
}  // namespace povtrace
