#include "render/hit_order.h"

#include <cmath>
#include <limits>

namespace povtrace {

double queueDistance(const BoundingBox& box, const Ray& ray) {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
    constexpr double kHuge = 2e10;      // POV-Ray's BOUND_HUGE
    if (isUnbounded(box)) return -kInfinity;
    // POV-Ray keeps the box as a single-precision corner and size, and the ray's origin and the
    // reciprocals of its direction in single precision too.
    double entry = -kHuge, exit = kHuge;
    for (int axis = 0; axis < 3; ++axis) {
        const float corner = float(box.minimum[axis]);
        const float size = float(box.maximum[axis] - box.minimum[axis]);
        const float origin = float(ray.origin[axis]);
        const double d = ray.direction[axis];
        if (d == 0.0) {
            if (origin < corner || origin > size + corner) return kInfinity;
            continue;
        }
        const float reciprocal = float(1.0 / d);
        const double near = double((corner - origin) * reciprocal);
        const double tNear = d > 0.0 ? near : near + double(size * reciprocal);
        const double tFar = d > 0.0 ? near + double(size * reciprocal) : near;
        if (axis == 0) {
            if (tFar < kEpsilon || tNear > tFar) return kInfinity;
            entry = tNear;
            exit = tFar;
            continue;
        }
        // The same narrowing, in POV-Ray's order of tests.
        if (tFar < exit) {
            if (tFar < kEpsilon) return kInfinity;
            if (tNear > entry) {
                if (tNear > tFar) return kInfinity;
                entry = tNear;
            } else if (entry > tFar) {
                return kInfinity;
            }
            exit = tFar;
        } else if (tNear > entry) {
            if (tNear > exit) return kInfinity;
            entry = tNear;
        }
    }
    return entry;
}

}  // namespace povtrace
