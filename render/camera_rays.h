#pragma once
// Primary rays: where each projection of POV-Ray 3.7 sends the ray through a point of the picture.

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "scene/camera.h"

#include <optional>

namespace povtrace {

// The ray through image position (x, y), in pixels from the top-left corner of the picture, or none
// where the projection sees nothing (outside a fisheye's circle): POV-Ray leaves such pixels
// transparent black.
std::optional<Ray> primaryRay(const Camera& camera, double x, double y, int width, int height);

// A box around every origin primaryRay gives: the camera's location, or the strip or rectangle the
// orthographic and the cylinder 3 and 4 projections spread their origins over.
BoundingBox primaryRayOrigins(const Camera& camera);

}  // namespace povtrace
