#pragma once
// The surface a texture is looked up on, for the patterns that read more than the point: slope reads
// the surface's normal (and, with point_at, where the surface is), aoi the angle between the normal
// and the ray that found it. World space, as POV-Ray's intersection holds them.

#include <glm/vec3.hpp>

namespace povtrace {

struct SurfacePoint {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0, 1.0, 0.0};  // the shading normal, unit length (POV-Ray's PNormal)
    glm::dvec3 rayDirection{0.0, 0.0, 1.0};
};

}  // namespace povtrace
