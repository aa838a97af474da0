#pragma once
// The sphere sweep as POV-Ray 3.7 draws it. Each segment of the spline sweeps a sphere whose centre
// and radius are polynomials in u over [0, 1] (degree 1 for linear_spline, 3 for b_spline and
// cubic_spline); its side is the envelope of those spheres, where the ray meets a sphere and the
// sphere's derivative in u at once, which after t is eliminated is a polynomial in u. Each segment is
// closed at its ends by the plane discs where the envelope leaves the end spheres, and the modeling
// spheres at the joints are parts of their own. The parts' crossings, sorted, are merged into one
// surface by counting how many parts the ray is inside.

#include "geometry/ray.h"
#include "geometry/shape_hits.h"
#include "scene/shape.h"

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace povtrace {

// One segment: centre(u) = sum center[k] u^k and radius(u) = sum radius[k] u^k for k < terms.
struct SweepSegment {
    int terms = 2;
    std::array<glm::dvec3, 4> center{};
    std::array<double, 4> radius{};
};

std::vector<SweepSegment> sweepSegments(const SphereSweep& sweep);

void sphereSweepHits(const SphereSweep& sweep, const Ray& ray, double minDistance, double maxDistance,
                     std::vector<LocalHit>& hits);

bool sphereSweepInside(const SphereSweep& sweep, const glm::dvec3& p);

}  // namespace povtrace
