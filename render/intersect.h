#pragma once
// Ray-shape intersection for each primitive of the scene model.

#include "render/ray.h"
#include "scene/shape.h"
#include "scene/transform.h"

#include <optional>

namespace povtrace {

struct SurfaceHit {
    double distance = 0.0;
    glm::dvec3 normal{0.0};  // pointing out of the shape (not necessarily toward the ray); unit length
                             // in the space the ray was given in
};

// The nearest intersection with distance in (minDistance, maxDistance), if any. The ray is in the
// shape's own space and its direction need not be a unit vector: distances are in units of it.
std::optional<SurfaceHit> intersect(const Shape& shape, const Ray& ray, double minDistance, double maxDistance);

// The same for a placed object: the ray (world space, unit direction) is carried into the object's
// space through the inverse transformation, and the normal back out; distances stay world distances.
std::optional<SurfaceHit> intersect(const Shape& shape, const Transform& transform, const Ray& ray,
                                    double minDistance, double maxDistance);

}  // namespace povtrace
