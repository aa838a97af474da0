#pragma once

#include <glm/vec3.hpp>

#include <utility>

namespace povtrace {

// A ray: the points origin + t * direction. The renderer's rays have unit directions; trace() passes
// the scene's direction as written, and distances are then in units of it.
struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0, 0, 1};

    glm::dvec3 at(double t) const { return origin + t * direction; }
};

// Narrows (from, to) to the distances at which the ray is inside the axis-aligned box; false where
// that leaves nothing. Along an axis the ray does not move in, only whether its origin lies within
// the slab counts.
inline bool clipToSlabs(const glm::dvec3& minimum, const glm::dvec3& maximum, const Ray& ray, double& from,
                        double& to) {
    for (int axis = 0; axis < 3; ++axis) {
        const double o = ray.origin[axis], d = ray.direction[axis];
        if (d == 0.0) {
            if (o < minimum[axis] || o > maximum[axis]) return false;
            continue;
        }
        double t1 = (minimum[axis] - o) / d, t2 = (maximum[axis] - o) / d;
        if (t1 > t2) std::swap(t1, t2);
        if (t1 > from) from = t1;
        if (t2 < to) to = t2;
        if (from > to) return false;
    }
    return true;
}

}  // namespace povtrace
