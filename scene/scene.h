#pragma once
// Everything the parser learned from a scene file and the renderer needs to draw it.

#include "scene/atmosphere.h"
#include "scene/boxed.h"
#include "scene/camera.h"
#include "scene/color.h"
#include "scene/copy_on_write.h"
#include "scene/interior.h"
#include "scene/light.h"
#include "scene/radiosity.h"
#include "scene/photons.h"
#include "scene/shape.h"
#include "scene/texture.h"
#include "scene/transform.h"

#include <deque>
#include <optional>
#include <vector>

namespace povtrace {

// An object's photons { } block.
struct ObjectPhotons {
    bool target = false;  // photons are shot at this object
    double spacingMultiplier = 1.0;
    // Unset: as the light says. POV-Ray tells 'off' apart from not given.
    std::optional<bool> refraction;
    std::optional<bool> reflection;
    bool collect = true;
    bool passThrough = false;
    bool given = false;  // written for this object: its children take it over
};

struct SceneObject {
    Shape shape;
    CopyOnWrite<Texture> texture;  // in world space: transformations of the object have moved it along
    Transform transform;  // object space to world space
    bool hasTexture = false;  // false: the object takes its parent's texture, or #default's
    // interior_texture: how the inside of the surface looks (needs the outside texture given too).
    Boxed<Texture> interiorTexture;
    // clipped_by: only the parts of the surface inside every one of these are kept. bounded_by: the
    // object lies within these (a hint that may cut it where it does not). Both are in the object's
    // own space, placed by its transformation like the shape.
    std::vector<SceneObject> clippedBy;
    std::vector<SceneObject> boundedBy;
    bool inverse = false;  // inside and outside swapped
    Boxed<Interior> interior;  // boxed: most objects have none
    bool noShadow = false;
    bool noImage = false;
    bool noReflection = false;
    bool doubleIlluminate = false;
    bool noRadiosity = false;  // unseen by radiosity's rays
    bool hollow = false;
    bool cutawayTextures = false;  // intersection and difference: the cut faces wear the children's textures
    bool uvMapping = false;  // uv_mapping: textures follow the surface's uv coordinates
    ObjectPhotons photons;
    double radiosityImportance = -1.0;  // radiosity { importance F }; below 0: the global default
};

struct GlobalSettings {
    std::optional<double> assumedGamma;  // unset: decided by the language version, as in POV-Ray 3.7
    glm::dvec3 ambientLight{1.0};
    int maxTraceLevel = 5;
    double adcBailout = 1.0 / 255.0;
    std::optional<int> noiseGenerator;  // unset: the default of the scene's language version
    // irid_wavelength: the wavelengths iridescence uses for red, green and blue, in micrometres.
    // POV-Ray 3.7 starts from the dominant ones (700, 520, 480 nm), not its documented 0.25, 0.18, 0.14.
    glm::dvec3 iridWavelength{0.70, 0.52, 0.48};
    int numberOfWaves = 10;  // the sources of the ripples and waves patterns
    std::optional<RadiositySettings> radiosity;  // set: radiosity replaces the ambient term
    std::optional<PhotonSettings> photons;  // unset: no photons
};

struct Scene {
    Camera camera;
    std::vector<LightSource> lights;
    // A deque: objects never move once placed, so a scene of many objects does not copy them all
    // each time the list grows.
    std::deque<SceneObject> objects;
    Color background{glm::dvec3(0.0), 0.0, 1.0};  // POV-Ray's: black and fully transparent
    std::vector<Media> atmosphere;  // media { } outside any object
    std::vector<Fog> fogs;          // in the order written
    std::vector<Rainbow> rainbows;  // in the order written
    std::optional<SkySphere> skySphere;  // the last one the scene gives
    GlobalSettings globals;
    // The language version in effect at the end of parsing: #version, or 3.62 when the scene never says.
    double languageVersion = 3.62;
};

}  // namespace povtrace
