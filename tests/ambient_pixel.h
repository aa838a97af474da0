#pragma once
// The one pixel of a scene seen straight on by an orthographic camera at <0, 0, -1>, lit by ambient
// light 1 alone at gamma 1: with `finish { ambient 1 diffuse 0 }` the pixel is the pigment there.

#include "render/renderer.h"
#include "tests/scene_text.h"

#include <glm/vec4.hpp>

#include <string>

namespace povtrace {

inline glm::vec4 ambientPixelOf(const std::string& text) {
    const Scene scene = parseSceneText("global_settings { assumed_gamma 1 ambient_light 1 }\n"
                                       "camera { orthographic location <0, 0, -1> look_at 0 right x up y }\n" + text)
                            .scene;
    RenderSettings settings;
    settings.width = settings.height = 1;
    settings.threads = 1;
    return render(scene, settings).at(0, 0);
}

}  // namespace povtrace
