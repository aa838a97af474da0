#include "geometry/container.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON (a direction component this small is parallel to a face), its box's tolerances,
// and BOUND_HUGE, where a ray that never leaves a slab stops.
constexpr double kEpsilon = 1e-10;
constexpr double kDepthTolerance = 1e-6;
constexpr double kCloseTolerance = 1e-6;
constexpr double kBoundHuge = 2e10;

bool boxSpan(const glm::dvec3& low, const glm::dvec3& high, const Ray& ray, ContainerSpan& span) {
    double entry = 0.0, exit = kBoundHuge;
    int entryAxis = -1, exitAxis = -1;
    double entrySign = 0, exitSign = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const double d = ray.direction[axis], o = ray.origin[axis];
        if (std::abs(d) <= kEpsilon) {
            if (o < low[axis] || o > high[axis]) return false;
            continue;
        }
        const double sign = d > 0 ? 1.0 : -1.0;  // the outward normal's sign on the face left by
        const double leave = ((d > 0 ? high : low)[axis] - o) / d;
        const double enter = ((d > 0 ? low : high)[axis] - o) / d;
        // The first axis takes its faces as they come; later ones within the tolerance of a face
        // already chosen take the corner's face the ray runs more squarely into, as POV-Ray does.
        const double tolerance = axis == 0 ? 0.0 : kCloseTolerance;
        const auto squarer = [&](int other) { return other < 0 || std::abs(d) > std::abs(ray.direction[other]); };
        if (leave < entry) return false;
        if (leave <= exit - tolerance) {
            exit = leave, exitAxis = axis, exitSign = sign;
        } else if (leave <= exit + tolerance && squarer(exitAxis)) {
            exitAxis = axis, exitSign = sign;
        }
        if (enter >= entry + tolerance) {
            if (enter > exit) return false;
            entry = enter, entryAxis = axis, entrySign = -sign;
        } else if (enter >= entry - tolerance && squarer(entryAxis)) {
            entryAxis = axis, entrySign = -sign;
        }
    }
    if (exit < kDepthTolerance) return false;
    span = {entry, exit, glm::dvec3(0.0), glm::dvec3(0.0)};
    if (entryAxis >= 0) span.entryNormal[entryAxis] = entrySign;
    if (exitAxis >= 0) span.exitNormal[exitAxis] = exitSign;
    return true;
}

bool sphereSpan(const glm::dvec3& center, double radius, const Ray& ray, ContainerSpan& span) {
    // Solved along the unit direction, as POV-Ray does, then scaled back to the ray's parameter.
    const double length = glm::length(ray.direction);
    const glm::dvec3 unit = ray.direction / length;
    const glm::dvec3 toCenter = center - ray.origin;
    const double distanceSquared = glm::dot(toCenter, toCenter);
    const double closest = glm::dot(toCenter, unit);
    const double radiusSquared = radius * radius;
    if (distanceSquared >= radiusSquared && closest < kEpsilon) return false;
    const double halfChordSquared = radiusSquared - distanceSquared + closest * closest;
    if (halfChordSquared <= kEpsilon) return false;
    const double halfChord = std::sqrt(halfChordSquared);
    span.entry = (closest - halfChord) / length;
    span.exit = (closest + halfChord) / length;
    span.entryNormal = (ray.at(span.entry) - center) / radius;
    span.exitNormal = (ray.at(span.exit) - center) / radius;
    return true;
}

}  // namespace

bool containerSpan(const Container& container, const Ray& ray, ContainerSpan& span) {
    return container.sphere ? sphereSpan(container.center, container.radius, ray, span)
                            : boxSpan(container.corner1, container.corner2, ray, span);
}

bool containerInside(const Container& container, const glm::dvec3& p) {
    if (container.sphere) {
        const glm::dvec3 d = p - container.center;
        return glm::dot(d, d) <= container.radius * container.radius;
    }
    return glm::all(glm::greaterThanEqual(p, container.corner1)) && glm::all(glm::lessThanEqual(p, container.corner2));
}

}  // namespace povtrace
