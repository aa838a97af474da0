#pragma once
// The ovus as POV-Ray 3.7 draws it: a bottom sphere of radius b about the origin and a top sphere of
// radius t about <0, b, 0>, joined by the "lemon" of a spindle torus about the y axis whose tube, of
// radius 2 max(b, t), touches both spheres from inside. Each sphere shows below (above) the circle
// where it touches the tube; the tube shows between.

#include "geometry/ray.h"
#include "geometry/shape_hits.h"
#include "scene/shape.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

// Where the joining tube lies, worked out from the two radii.
struct OvusLayout {
    double tubeRadius;      // of the tube's circle, 2 max(b, t)
    double tubeCenterOut;   // the circle's center lies this far across the axis from the point it draws
    double tubeCenterY;     // and at this height
    double bottomSeamY;     // where the tube touches the bottom sphere
    double topSeamY;        // and the top one
};

OvusLayout ovusLayout(const Ovus& ovus);

void ovusHits(const Ovus& ovus, const Ray& ray, double minDistance, double maxDistance, std::vector<LocalHit>& hits);

bool ovusInside(const Ovus& ovus, const glm::dvec3& p);

}  // namespace povtrace
