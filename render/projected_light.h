#pragma once
// light_source { ... projected_through { OBJECT } }: the light reaches a point only along rays that
// pass through the object on their way to the light, as POV-Ray 3.7 has it. Only what lies between
// the point and the object can shadow such a light; the object itself and whatever lies beyond it
// (towards the light) cannot. A shadowless light is then not shadowed at all, but still projected.

#include "geometry/ray.h"
#include "scene/scene.h"

#include <optional>

namespace povtrace {

// Along the shadow ray from a lit point towards the light (`lightDistance` away), how far the objects
// that can shadow the light may lie: up to just short of the projecting object's nearest surface.
// None when the ray misses the object or meets it only beyond the light: then no light arrives.
std::optional<double> projectedShadowReach(const SceneObject& projector, const Ray& toLight, double lightDistance);

}  // namespace povtrace
