#include "texture/surface_point.h"

#include "geometry/surface_uv.h"

namespace povtrace {

glm::dvec3 uvPoint(const SurfacePoint& surface) {
    const glm::dvec2 uv = surface.primitive
                              ? surfaceUv(*surface.primitive, surface.element, surface.localPoint, surface.point, surface.parameters)
                              : surface.uv;
    return {uv.x, uv.y, 0.0};
}

}  // namespace povtrace
