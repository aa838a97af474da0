#pragma once
// The surface a texture is looked up on, for the patterns that read more than the point: slope reads
// the surface's normal (and, with point_at, where the surface is), aoi the angle between the normal
// and the ray that found it. World space, as POV-Ray's intersection holds them. uv_mapping items read
// the surface's (u, v) coordinates (geometry/surface_uv.h).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace povtrace {

struct SurfacePoint {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0, 1.0, 0.0};  // the shading normal, unit length (POV-Ray's PNormal)
    glm::dvec3 rayDirection{0.0, 0.0, 1.0};
    glm::dvec2 uv{0.0};
};

// Where uv_mapping looks its item up: <u, v, 0>, which the item's own transformations then move.
inline glm::dvec3 uvPoint(const SurfacePoint& surface) { return {surface.uv.x, surface.uv.y, 0.0}; }

}  // namespace povtrace
