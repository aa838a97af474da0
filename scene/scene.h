#pragma once
// Everything the parser learned from a scene file and the renderer needs to draw it.

#include "scene/camera.h"
#include "scene/color.h"
#include "scene/light.h"
#include "scene/shape.h"
#include "scene/texture.h"
#include "scene/transform.h"

#include <optional>
#include <vector>

namespace povtrace {

struct SceneObject {
    Shape shape;
    Texture texture;
    Transform transform;  // object space to world space
    bool hasTexture = false;  // false: the object takes its parent's texture, or #default's
    bool noShadow = false;
    bool noImage = false;
    bool noReflection = false;
    bool doubleIlluminate = false;
    bool hollow = false;
};

struct GlobalSettings {
    std::optional<double> assumedGamma;  // unset: decided by the language version, as in POV-Ray 3.7
    glm::dvec3 ambientLight{1.0};
    int maxTraceLevel = 5;
    double adcBailout = 1.0 / 255.0;
    std::optional<int> noiseGenerator;  // unset: the default of the scene's language version
};

struct Scene {
    Camera camera;
    std::vector<LightSource> lights;
    std::vector<SceneObject> objects;
    Color background;  // black, fully opaque
    GlobalSettings globals;
    // The language version in effect at the end of parsing: #version, or 3.62 when the scene never says.
    double languageVersion = 3.62;
};

}  // namespace povtrace
