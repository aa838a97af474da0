#pragma once
// The surface a texture is looked up on, for the patterns that read more than the point: slope reads
// the surface's normal (and, with point_at, where the surface is), aoi the angle between the normal
// and the ray that found it. World space, as POV-Ray's intersection holds them. uv_mapping items read
// the surface's (u, v) coordinates (geometry/surface_uv.h).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace povtrace {

struct SceneObject;

struct SurfacePoint {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0, 1.0, 0.0};  // the shading normal, unit length (POV-Ray's PNormal)
    glm::dvec3 rayDirection{0.0, 0.0, 1.0};
    // The (u, v) where no primitive is given (the tests give it directly).
    glm::dvec2 uv{0.0};
    // The primitive hit, its mesh triangle and the hit in its own space: the (u, v) is worked out
    // from them only when a uv_mapping asks (on a sphere it costs an asin and an acos).
    const SceneObject* primitive = nullptr;
    int element = -1;
    glm::dvec3 localPoint{0.0};
    glm::dvec2 parameters{0.0};  // a bicubic patch's own (u, v) at the hit
};

// Where uv_mapping looks its item up: <u, v, 0>, which the item's own transformations then move.
glm::dvec3 uvPoint(const SurfacePoint& surface);

}  // namespace povtrace
