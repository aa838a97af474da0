#include "render/projected_light.h"

#include "geometry/intersect.h"

#include <limits>

namespace povtrace {

namespace {

constexpr double kMinHitDistance = 1e-4;  // POV-Ray's MIN_ISECT_DEPTH
constexpr double kSmallTolerance = 1e-3;  // POV-Ray's SMALL_TOLERANCE: the gap left before the object

}  // namespace

std::optional<double> projectedShadowReach(const SceneObject& projector, const Ray& toLight, double lightDistance) {
    const std::optional<SurfaceHit> hit =
        nearestHit(projector, toLight, kMinHitDistance, std::numeric_limits<double>::infinity());
    if (!hit || hit->distance >= lightDistance) return std::nullopt;
    return hit->distance - kSmallTolerance;
}

}  // namespace povtrace
