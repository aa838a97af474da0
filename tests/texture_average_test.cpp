// texture { average texture_map { ... } }: every texture of the map at once, each by its weight over
// the weights' sum (POV-Ray's ComputeAverageTextureColours), in the colour and in shadows alike.

#include "tests/ambient_pixel.h"

#include <gtest/gtest.h>

#include <string>

namespace povtrace {
namespace {

// The plane's pigment as its texture blends it.
glm::vec4 pixelOf(const std::string& texture) { return ambientPixelOf("plane { z, 0 texture { " + texture + " } }\n"); }

TEST(TextureAverage, WeighsEachTextureByItsShareOfTheWeights) {
    // 3 parts red, 1 part blue: (0.75, 0, 0.25).
    const glm::vec4 c = pixelOf(
        "average texture_map { [3 pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 }]"
        " [1 pigment { rgb <0, 0, 1> } finish { ambient 1 diffuse 0 }] }");
    EXPECT_NEAR(c.r, 0.75, 1e-6);
    EXPECT_NEAR(c.g, 0.0, 1e-6);
    EXPECT_NEAR(c.b, 0.25, 1e-6);
}

TEST(TextureAverage, WithoutWeightsEveryTextureCountsTheSame) {
    const glm::vec4 c = pixelOf(
        "average texture_map { [pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 }]"
        " [pigment { rgb <0, 1, 0> } finish { ambient 1 diffuse 0 }]"
        " [pigment { rgb <0, 0, 1> } finish { ambient 1 diffuse 0 }] }");
    EXPECT_NEAR(c.r, 1.0 / 3.0, 1e-6);
    EXPECT_NEAR(c.g, 1.0 / 3.0, 1e-6);
    EXPECT_NEAR(c.b, 1.0 / 3.0, 1e-6);
}

}  // namespace
}  // namespace povtrace
