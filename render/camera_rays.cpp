#include "render/camera_rays.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;
constexpr double kHuge = 2e10;  // POV-Ray's BOUND_HUGE: a panoramic ray straight up or down

double radians(double degrees) { return degrees * M_PI / 180.0; }

// Rodrigues' rotation of v about `axis` by `angle` radians, as POV-Ray's axis rotation turns points.
glm::dvec3 rotated(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
    const glm::dvec3 k = glm::normalize(axis);
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1 - c);
}

// The camera's three vectors as the projection uses them. The curved projections (cylinder, ultra
// wide angle, fisheye, omnimax) take unit vectors and keep the lengths as the aspect ratio.
struct Frame {
    glm::dvec3 location, direction, right, up;
    double rightLength, upLength;
};

bool usesUnitVectors(Projection projection) {
    switch (projection) {
    case Projection::Cylinder:
    case Projection::UltraWideAngle:
    case Projection::Fisheye:
    case Projection::Omnimax: return true;
    default: return false;
    }
}

Frame frameOf(const Camera& camera) {
    Frame f{camera.location, camera.direction, camera.right, camera.up, glm::length(camera.right),
            glm::length(camera.up)};
    if (usesUnitVectors(camera.projection)) {
        f.direction = glm::normalize(f.direction);
        f.right = glm::normalize(f.right);
        f.up = glm::normalize(f.up);
    }
    return f;
}

// The viewing angle: 90 degrees unless the scene gives one.
double viewingAngle(const Camera& camera) { return camera.angle > 0 ? camera.angle : 90.0; }

// A point (u, v) of the unit disc as a direction `polar` radians off the axis, at the disc's angle.
glm::dvec3 onSphere(const Frame& f, double u, double v, double polar) {
    const double radius = std::sqrt(u * u + v * v);
    double azimuth = 0;
    if (radius != 0) azimuth = u < 0 ? M_PI - std::asin(v / radius) : std::asin(v / radius);
    const double sinPolar = std::sin(polar);
    return std::cos(azimuth) * sinPolar * f.right + std::sin(azimuth) * sinPolar * f.up + std::cos(polar) * f.direction;
}

std::optional<Ray> fisheye(const Camera& camera, const Frame& f, double sx, double sy) {
    const double u = 2 * sx * f.rightLength, v = 2 * sy * f.upLength;
    const double radius = std::sqrt(u * u + v * v);
    if (radius > 1) return std::nullopt;
    return Ray{f.location, onSphere(f, u, v, radius * radians(viewingAngle(camera)) / 2)};
}

std::optional<Ray> omnimax(const Frame& f, double sx, double sy) {
    // The dome's frame: 1.283458 is its aspect ratio; the polar angle is a fitted polynomial of the
    // radius, and nothing below 45 degrees under the axis is seen.
    constexpr double kDomeAspect = 1.283458;
    const double aspect = f.rightLength / f.upLength;
    double u = 2 * sx, v = 2 * sy;
    if (aspect > kDomeAspect) {
        u *= aspect / kDomeAspect;
        v = (v - 1) / kDomeAspect + 1;
    } else if (aspect > 1) {
        v = (v - 1) / aspect + 1;
    } else {
        v /= aspect;
    }
    const double radius = std::sqrt(u * u + v * v);
    if (radius > 1) return std::nullopt;
    const double polar = 1.411269 * radius - 0.09439 * std::pow(radius, 3) + 0.25674 * std::pow(radius, 5);
    double azimuth = 0;
    if (radius != 0) azimuth = u < 0 ? M_PI - std::asin(v / radius) : std::asin(v / radius);
    if (std::sin(azimuth) * std::sin(polar) < std::tan(radians(135)) * std::cos(polar)) return std::nullopt;
    return Ray{f.location, onSphere(f, u, v, polar)};
}

std::optional<Ray> panoramic(const Frame& f, double sx, double sy) {
    const double longitude = (0.5 - sx) * M_PI;
    const double latitude = sy * M_PI;
    double height;
    if (std::abs(M_PI / 2 - std::abs(latitude)) < kEpsilon) height = latitude > 0 ? kHuge : -kHuge;
    else height = std::tan(latitude);
    return Ray{f.location, std::cos(longitude) * f.right + height * f.up + std::sin(longitude) * f.direction};
}

std::optional<Ray> ultraWideAngle(const Camera& camera, const Frame& f, double sx, double sy) {
    const double angle = radians(viewingAngle(camera));
    const double u = sx * angle, v = sy * angle * f.upLength / f.rightLength;
    return Ray{f.location, std::sin(u) * f.right + std::sin(v) * f.up + std::cos(u) * std::cos(v) * f.direction};
}

// Types 1 and 3 wrap the picture's width around the up axis, 2 and 4 its height around the right
// axis; 3 and 4 spread the origins along the axis instead of the directions.
std::optional<Ray> cylinder(const Camera& camera, const Frame& f, double sx, double sy) {
    const double angle = radians(viewingAngle(camera));
    switch (camera.cylinderType) {
    case 1: return Ray{f.location, std::sin(sx * angle) * f.right + sy * f.upLength * f.up + std::cos(sx * angle) * f.direction};
    case 2:
        return Ray{f.location, sx * f.rightLength * f.right + std::sin(sy * angle) * f.up + std::cos(sy * angle) * f.direction};
    case 3:
        return Ray{f.location + sy * f.upLength * f.up, std::sin(sx * angle) * f.right + std::cos(sx * angle) * f.direction};
    default:
        return Ray{f.location + sx * f.rightLength * f.right, std::sin(sy * angle) * f.up + std::cos(sy * angle) * f.direction};
    }
}

std::optional<Ray> spherical(const Camera& camera, const Frame& f, double sx, double sy) {
    const double horizontal = camera.angle > 0 ? camera.angle : 360.0;
    const double vertical = camera.angle > 0 ? (camera.verticalAngle > 0 ? camera.verticalAngle : horizontal / 2) : 180.0;
    const glm::dvec3 latitude = rotated(f.direction, f.right, -radians(sy * vertical));
    return Ray{f.location, rotated(latitude, f.up, radians(sx * horizontal))};
}

}  // namespace

std::optional<Ray> primaryRay(const Camera& camera, double x, double y, int width, int height) {
    // POV-Ray 3.7 moves (x, y) to the pixel's centre as ((x + 0.5), (y - 0.5)) measured against
    // height - 1: an integer (x, y) is the centre of that pixel (verified against povray 3.7.0.10:
    // corner sampling leaves every edge off by half a pixel). (sx, sy) run from -0.5 to 0.5, y up.
    const double sx = (x + 0.5) / width - 0.5;
    const double sy = ((height - 1) - (y - 0.5)) / height - 0.5;
    const Frame f = frameOf(camera);
    std::optional<Ray> ray;
    switch (camera.projection) {
    case Projection::Orthographic: ray = Ray{f.location + sx * f.right + sy * f.up, f.direction}; break;
    case Projection::Fisheye: ray = fisheye(camera, f, sx, sy); break;
    case Projection::Omnimax: ray = omnimax(f, sx, sy); break;
    case Projection::Panoramic: ray = panoramic(f, sx, sy); break;
    case Projection::UltraWideAngle: ray = ultraWideAngle(camera, f, sx, sy); break;
    case Projection::Cylinder: ray = cylinder(camera, f, sx, sy); break;
    case Projection::Spherical: ray = spherical(camera, f, sx, sy); break;
    default: ray = Ray{f.location, f.direction + sx * f.right + sy * f.up}; break;
    }
    if (ray) ray->direction = glm::normalize(ray->direction);
    return ray;
}

BoundingBox primaryRayOrigins(const Camera& camera) {
    // A tenth more than the picture on every side covers anti-aliasing's samples beyond the edge.
    glm::dvec3 reach{0.0};
    if (camera.projection == Projection::Orthographic) reach = 0.6 * (glm::abs(camera.right) + glm::abs(camera.up));
    if (camera.projection == Projection::Cylinder && camera.cylinderType == 3) reach = 0.6 * glm::abs(camera.up);
    if (camera.projection == Projection::Cylinder && camera.cylinderType == 4) reach = 0.6 * glm::abs(camera.right);
    return {camera.location - reach, camera.location + reach};
}

}  // namespace povtrace
