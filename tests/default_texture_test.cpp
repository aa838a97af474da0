// An object that gives no texture wears #default's as it stands when the object is put in the
// scene, as POV-Ray's Post_Process gives it, not as it stood where the object was declared.

#include "tests/ambient_pixel.h"

#include <gtest/gtest.h>

#include <string>

namespace povtrace {
namespace {

const std::string kRed = "#default { texture { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } } }\n";
const std::string kBlue = "#default { texture { pigment { rgb <0, 0, 1> } finish { ambient 1 diffuse 0 } } }\n";

TEST(DefaultTexture, ADeclaredObjectWearsTheDefaultWhereItIsPlaced) {
    const glm::vec4 c = ambientPixelOf(kRed + "#declare Wall = plane { z, 0 }\n" + kBlue + "object { Wall }\n");
    EXPECT_NEAR(c.r, 0.0, 1e-6);
    EXPECT_NEAR(c.b, 1.0, 1e-6);
}

TEST(DefaultTexture, SoDoTheChildrenOfADeclaredUnion) {
    const glm::vec4 c = ambientPixelOf(kRed + "#declare Wall = union { plane { z, 0 } sphere { <0, 0, 5>, 1 } }\n" + kBlue +
                                "object { Wall }\n");
    EXPECT_NEAR(c.r, 0.0, 1e-6);
    EXPECT_NEAR(c.b, 1.0, 1e-6);
}

TEST(DefaultTexture, AnObjectsOwnPigmentTakesTheDefaultOfWhereItWasWritten) {
    // The pigment starts from #default's as it stood there (red); its finish, too: ambient 1.
    const glm::vec4 c = ambientPixelOf(kRed + "#declare Wall = plane { z, 0 pigment { rgb <0, 1, 0> } }\n" + kBlue +
                                "object { Wall }\n");
    EXPECT_NEAR(c.g, 1.0, 1e-6);
    EXPECT_NEAR(c.b, 0.0, 1e-6);
}

}  // namespace
}  // namespace povtrace
