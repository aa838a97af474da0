#include "render/light_ray.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;

// 0 below `low`, 1 from `high` on, a smooth cubic between.
double cubicStep(double low, double high, double x) {
    if (x < low) return 0.0;
    if (x >= high) return 1.0;
    x = (x - low) / (high - low);
    return (3.0 - 2.0 * x) * x * x;
}

glm::dvec3 spotDirection(const LightSource& light) {
    const glm::dvec3 d = light.pointAt - light.position;
    const double length = glm::length(d);
    return length > kEpsilon ? d / length : d;
}

}  // namespace

LightRay lightRay(const LightSource& light, const glm::dvec3& point, const glm::dvec3& offset) {
    const glm::dvec3 center = light.position + offset;
    LightRay ray;
    if (light.kind == LightKind::Cylinder) {
        // Light runs parallel to the cylinder's axis: the shadow ray goes straight back along it.
        glm::dvec3 axis = center - light.pointAt;
        const double axisLength = glm::length(axis);
        ray.distance = glm::dot(center - point, axis) / axisLength;
        ray.direction = axis / axisLength;
    } else {
        const glm::dvec3 toLight = center - point;
        ray.distance = glm::length(toLight);
        ray.direction = toLight / ray.distance;
    }
    if (light.parallel) {
        if (light.hasAreaLight) {
            const glm::dvec3 v = glm::normalize(center - light.pointAt);
            ray.distance *= glm::dot(v, ray.direction);
            ray.direction = v;
        } else {
            const glm::dvec3 d = spotDirection(light);
            ray.distance *= -glm::dot(d, ray.direction);
            ray.direction = -d;
        }
    }
    return ray;
}

double lightAttenuation(const LightSource& light, const glm::dvec3& point, const LightRay& ray) {
    double attenuation = 1.0;
    switch (light.kind) {
    case LightKind::Point: break;
    case LightKind::Spotlight: {
        const double c = -glm::dot(ray.direction, spotDirection(light));
        if (c <= 0.0) return 0.0;
        attenuation = std::pow(c, light.tightness);
        const double radius = std::cos(light.radius * std::numbers::pi / 180.0);
        const double falloff = std::cos(light.falloff * std::numbers::pi / 180.0);
        if (radius > 0.0 && c < radius) attenuation *= cubicStep(falloff, radius, c);
        break;
    }
    case LightKind::Cylinder: {
        const glm::dvec3 axis = spotDirection(light);
        const glm::dvec3 fromCenter = point - light.position;
        const double along = glm::dot(fromCenter, axis);
        if (along <= 0.0) return 0.0;
        const double off = glm::length(fromCenter - along * axis);
        if (off >= light.falloff) return 0.0;
        const double closeness = 1.0 - off / light.falloff;
        attenuation = std::pow(closeness, light.tightness);
        if (light.radius > 0.0 && off > light.radius)
            attenuation *= cubicStep(0.0, 1.0 - light.radius / light.falloff, closeness);
        break;
    }
    }
    if (attenuation > 0.0 && light.fadePower > 0.0 && std::fabs(light.fadeDistance) > kEpsilon)
        attenuation *= 2.0 / (1.0 + std::pow(ray.distance / light.fadeDistance, light.fadePower));
    return attenuation;
}

}  // namespace povtrace
