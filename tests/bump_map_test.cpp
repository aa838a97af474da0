// bump_map's heights against values worked out by hand: a picture is data (its file values, not
// decoded by the file type's gamma), and use_index takes a palette picture's stored indices.
#include "texture/image_lookup.h"
#include "texture/normal_perturbation.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace povtrace {
namespace {

// A 5 x 5 picture whose grey rises by `step` per column.
Normal bumpMapOfRamp(const std::string& fileType, double step) {
    auto picture = std::make_shared<Image>(5, 5);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) picture->at(x, y) = glm::vec4(glm::vec3(float(0.2 + step * x)), 1);
    Normal normal;
    normal.pattern = makePattern(PatternKind::BumpMap);
    normal.pattern.parameters.edit().image.fileType = fileType;
    normal.pattern.parameters.edit().image.picture = picture;
    normal.amount = 2.0;
    return normal;
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-6);
    EXPECT_NEAR(actual.y, expected.y, 1e-6);
    EXPECT_NEAR(actual.z, expected.z, 1e-6);
}

TEST(BumpMap, TakesAPngPictureAsItsFileValues) {
    // Heights 2 * 0.1 apart per pixel, as for a linear file: the triangle (-1, h - 0.2, 1), (0, h, 0),
    // (1, h + 0.2, 1) has the normal (-0.2, 1, 0), in the frame (x, n, x cross n) of n = -z. Decoded
    // as sRGB the three heights would not lie on a line of that slope.
    const glm::dvec3 bent = perturbedNormal(bumpMapOfRamp("png", 0.1), {0.5, 0.5, 0}, {0, 0, -1}, LookupSettings{});
    expectNear(bent, glm::normalize(glm::dvec3(-0.2, 0, -1)));
}

TEST(BumpMap, DecodesByTheGammaTheSceneNames) {
    // gamma 2: the greys 0.3, 0.4, 0.5 around column 2 become 0.09, 0.16, 0.25; heights twice those.
    Normal normal = bumpMapOfRamp("png", 0.1);
    normal.pattern.parameters.edit().image.gamma = 2.0;
    const glm::dvec3 centre(0, 0.32, 0), left(-1, 0.18, 1), right(1, 0.5, 1);
    const glm::dvec3 bump = glm::normalize(glm::cross(right - left, centre - left));
    const glm::dvec3 bent = perturbedNormal(normal, {0.5, 0.5, 0}, {0, 0, -1}, LookupSettings{});
    expectNear(bent, glm::normalize(glm::dvec3(bump.x, -bump.z, -bump.y)));
}

TEST(BumpMap, UseIndexTakesThePaletteIndicesAsHeights) {
    // A flat grey picture whose palette indices rise by 3 per column: with bump size 0.1 the heights
    // step by 0.3, so the triangle's normal is (-0.3, 1, 0).
    Normal normal = bumpMapOfRamp("png", 0.0);
    std::vector<std::uint8_t> indices(25);
    for (int i = 0; i < 25; ++i) indices[i] = std::uint8_t(3 * (i % 5));
    normal.pattern.parameters.edit().image.paletteIndices = std::make_shared<const std::vector<std::uint8_t>>(indices);
    normal.amount = 0.1;
    expectNear(perturbedNormal(normal, {0.5, 0.5, 0}, {0, 0, -1}, LookupSettings{}), {0, 0, -1});  // use_color
    normal.pattern.parameters.edit().image.use = ImageMap::Use::Index;
    expectNear(perturbedNormal(normal, {0.5, 0.5, 0}, {0, 0, -1}, LookupSettings{}),
               glm::normalize(glm::dvec3(-0.3, 0, -1)));
}

TEST(BumpMap, InterpolatedIndicesAreCutToAnInteger) {
    ImageMap image;
    image.picture = std::make_shared<Image>(4, 2);
    EXPECT_FALSE(imageIndexSample(image, 1.0, 0.5).has_value());  // no palette
    image.paletteIndices = std::make_shared<const std::vector<std::uint8_t>>(std::vector<std::uint8_t>{10, 11, 12, 13, 14, 15, 16, 17});
    EXPECT_EQ(imageIndexSample(image, 2.3, 1.7), 16);  // nearest: column 2 of the bottom row
    // Bilinear at (1, 0.5), moved by half a pixel to (1.5, 1): half of pixel (1, 0) and half of (0, 0),
    // 10.5, cut to 10.
    image.interpolate = 2;
    EXPECT_EQ(imageIndexSample(image, 1.0, 0.5), 10);
}

}  // namespace
}  // namespace povtrace
