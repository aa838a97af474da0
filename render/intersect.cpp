#include "render/intersect.h"

#include "scene/scene.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {

namespace {

std::optional<SurfaceHit> intersectSphere(const Sphere& sphere, const Ray& ray, double minDistance, double maxDistance) {
    // |o + t d - c|^2 = r^2:  a t^2 - 2 t b + (|oc|^2 - r^2) = 0, a = |d|^2, b = dot(c - o, d).
    // In object space d need not be a unit vector; t still measures along the world ray.
    const glm::dvec3 toCenter = sphere.center - ray.origin;
    const double a = glm::dot(ray.direction, ray.direction);
    const double b = glm::dot(toCenter, ray.direction);
    const double discriminant = b * b - a * (glm::dot(toCenter, toCenter) - sphere.radius * sphere.radius);
    if (discriminant < 0) return std::nullopt;
    const double root = std::sqrt(discriminant);
    for (const double t : {(b - root) / a, (b + root) / a}) {
        if (t > minDistance && t < maxDistance)
            return SurfaceHit{t, (ray.at(t) - sphere.center) / sphere.radius};
    }
    return std::nullopt;
}

std::optional<SurfaceHit> intersectPlane(const Plane& plane, const Ray& ray, double minDistance, double maxDistance) {
    const double slope = glm::dot(plane.normal, ray.direction);
    if (std::abs(slope) < 1e-10) return std::nullopt;
    const double t = (plane.distance - glm::dot(plane.normal, ray.origin)) / slope;
    if (t > minDistance && t < maxDistance) return SurfaceHit{t, plane.normal};
    return std::nullopt;
}

}  // namespace

std::optional<SurfaceHit> intersect(const Shape& shape, const Ray& ray, double minDistance, double maxDistance) {
    struct Visitor {
        const Ray& ray;
        double minDistance, maxDistance;
        std::optional<SurfaceHit> operator()(const Sphere& s) const { return intersectSphere(s, ray, minDistance, maxDistance); }
        std::optional<SurfaceHit> operator()(const Plane& p) const { return intersectPlane(p, ray, minDistance, maxDistance); }
        // Not drawn yet; the parser has said so. (Unions never get here: the parser flattens them.)
        std::optional<SurfaceHit> operator()(const Csg&) const { return std::nullopt; }
        std::optional<SurfaceHit> operator()(const UnmodelledShape&) const { return std::nullopt; }
    };
    return std::visit(Visitor{ray, minDistance, maxDistance}, shape);
}

std::optional<SurfaceHit> intersect(const Shape& shape, const Transform& transform, const Ray& ray,
                                    double minDistance, double maxDistance) {
    if (transform.isIdentity()) return intersect(shape, ray, minDistance, maxDistance);
    const Ray local{transform.inversePoint(ray.origin), transform.inverseDirection(ray.direction)};
    auto hit = intersect(shape, local, minDistance, maxDistance);
    if (hit) hit->normal = glm::normalize(transform.normal(hit->normal));
    return hit;
}

}  // namespace povtrace
