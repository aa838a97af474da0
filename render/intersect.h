#pragma once
// Ray-shape intersection for each primitive of the scene model.

#include "render/ray.h"
#include "scene/shape.h"

#include <optional>

namespace povtrace {

struct SurfaceHit {
    double distance = 0.0;
    glm::dvec3 normal{0.0};  // unit, pointing out of the shape (not necessarily toward the ray)
};

// The nearest intersection with distance in (minDistance, maxDistance), if any.
std::optional<SurfaceHit> intersect(const Shape& shape, const Ray& ray, double minDistance, double maxDistance);

}  // namespace povtrace
