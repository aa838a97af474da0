// An object that gives no texture wears #default's as it stands when the object is put in the
// scene, as POV-Ray's Post_Process gives it, not as it stood where the object was declared.

#include "lexer/source.h"
#include "parser/parser.h"
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <string>

namespace povtrace {
namespace {

// One pixel looking straight at the scene's plane, lit only by ambient light 1.
glm::vec4 pixelOf(const std::string& text) {
    SourceManager sources;
    const FileId file = sources.add("default_texture_test.pov",
                                    "#version 3.7;\nglobal_settings { assumed_gamma 1 ambient_light 1 }\n"
                                    "camera { orthographic location <0, 0, -1> look_at 0 right x up y }\n" + text);
    const Scene scene = parseScene(sources, file, ParseOptions{}).scene;
    RenderSettings settings;
    settings.width = settings.height = 1;
    settings.threads = 1;
    return render(scene, settings).at(0, 0);
}

const std::string kRed = "#default { texture { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } } }\n";
const std::string kBlue = "#default { texture { pigment { rgb <0, 0, 1> } finish { ambient 1 diffuse 0 } } }\n";

TEST(DefaultTexture, ADeclaredObjectWearsTheDefaultWhereItIsPlaced) {
    const glm::vec4 c = pixelOf(kRed + "#declare Wall = plane { z, 0 }\n" + kBlue + "object { Wall }\n");
    EXPECT_NEAR(c.r, 0.0, 1e-6);
    EXPECT_NEAR(c.b, 1.0, 1e-6);
}

TEST(DefaultTexture, SoDoTheChildrenOfADeclaredUnion) {
    const glm::vec4 c = pixelOf(kRed + "#declare Wall = union { plane { z, 0 } sphere { <0, 0, 5>, 1 } }\n" + kBlue +
                                "object { Wall }\n");
    EXPECT_NEAR(c.r, 0.0, 1e-6);
    EXPECT_NEAR(c.b, 1.0, 1e-6);
}

TEST(DefaultTexture, AnObjectsOwnPigmentTakesTheDefaultOfWhereItWasWritten) {
    // The pigment starts from #default's as it stood there (red); its finish, too: ambient 1.
    const glm::vec4 c = pixelOf(kRed + "#declare Wall = plane { z, 0 pigment { rgb <0, 1, 0> } }\n" + kBlue +
                                "object { Wall }\n");
    EXPECT_NEAR(c.g, 1.0, 1e-6);
    EXPECT_NEAR(c.b, 0.0, 1e-6);
}

}  // namespace
}  // namespace povtrace
