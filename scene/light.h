#pragma once
// A light source as POV-Ray 3.7 leaves it after parsing, with its defaults. Angles of a spotlight are
// kept in degrees as written; the renderer takes their cosines, as POV-Ray does when it parses.

#include "scene/color.h"

#include <glm/vec3.hpp>

#include <memory>
#include <optional>

namespace povtrace {

struct SceneObject;

enum class LightKind {
    Point,
    Spotlight,  // a cone from position towards pointAt: full inside radius, none outside falloff
    Cylinder,   // a cylinder of light along position -> pointAt
};

// area_light <axis1>, <axis2>, size1, size2 and its modifiers: a grid of point lights.
struct AreaLight {
    glm::dvec3 axis1{0, 0, 1};
    glm::dvec3 axis2{0, 1, 0};
    int size1 = 0;
    int size2 = 0;
    int adaptive = 100;  // POV-Ray's default when `adaptive` is not given: no adaptive subdivision
    bool jitter = false;
    bool circular = false;
    bool orient = false;
    bool fullIllumination = false;  // area_illumination
};

// photons { refraction B reflection B area_light } of a light.
struct LightPhotons {
    // Unset: as each target object says.
    std::optional<bool> refraction;
    std::optional<bool> reflection;
    bool areaLight = false;
};

struct LightSource {
    glm::dvec3 position{0.0};
    Color color{glm::dvec3(1.0)};
    LightKind kind = LightKind::Point;
    bool shadowless = false;  // a fill light: no shadows, no highlights
    bool parallel = false;    // rays all parallel to position -> pointAt
    glm::dvec3 pointAt{0, 0, 1};
    // Spotlight: degrees (defaults 30 and 45). Cylinder: distances (0.75 and 1).
    double radius = 0.0;
    double falloff = 0.0;
    double tightness = 0.0;
    double fadeDistance = 0.0;  // 0: no fading
    double fadePower = 0.0;
    bool mediaInteraction = true;
    bool mediaAttenuation = false;
    bool hasAreaLight = false;
    AreaLight area;
    LightPhotons photons;
    std::shared_ptr<const SceneObject> looksLike;         // drawn at the light, casting no shadow
    std::shared_ptr<const SceneObject> projectedThrough;  // light passes only through this object
};

struct Transform;

// Moves the light and all that hangs on it (point_at, the area's axes, looks_like and
// projected_through), as a transformation written in the light_source block does.
void transformLight(LightSource& light, const Transform& transform);

}  // namespace povtrace
