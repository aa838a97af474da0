#include "render/camera_rays.h"

#include "scene/scene.h"
#include "texture/normal_perturbation.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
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

// The projections whose rays a camera normal bends (at their screen position).
bool bendsByScreenPosition(Projection projection) {
    return projection == Projection::Perspective || projection == Projection::Orthographic;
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

int faceCount(const SceneObject& object) { return int(std::get<Mesh>(object.shape).data->triangles.size()); }

}  // namespace

CameraRays::CameraRays(const Camera& camera, const LookupSettings& lookup) : camera_(camera), lookup_(lookup) {
    if (FocalBlurLens::enabled(camera)) lens_.emplace(camera);
    if (camera.projection != Projection::MeshCamera) return;
    const MeshCameraSetup& setup = camera.mesh;
    if (setup.distribution <= 1) raysPerSample_ = setup.raysPerPixel;
    int total = 0;
    for (const auto& mesh : setup.meshes) {
        facesBefore_.push_back(total);
        total += faceCount(*mesh);
    }
    facesBefore_.push_back(total);
    if (setup.distribution != 3 || setup.meshes.empty()) return;
    const MeshData& data = *std::get<Mesh>(setup.meshes[0]->shape).data;
    const auto tenth = [](double t) { return std::clamp(int(t * 10), 0, 9); };
    for (std::size_t face = 0; face < data.triangles.size(); ++face) {
        const MeshTriangle& triangle = data.triangles[face];
        if (triangle.uvs[0] < 0) continue;
        glm::dvec2 low(INFINITY), high(-INFINITY);
        for (int uv : triangle.uvs) {
            low = glm::min(low, data.uvs[std::size_t(uv)]);
            high = glm::max(high, data.uvs[std::size_t(uv)]);
        }
        for (int u = tenth(low.x); u <= tenth(high.x); ++u)
            for (int v = tenth(low.y); v <= tenth(high.y); ++v) uvCells_[std::size_t(u * 10 + v)].push_back(int(face));
    }
}

std::optional<Ray> CameraRays::operator()(double x, double y, int width, int height, int number) const {
    if (camera_.projection == Projection::MeshCamera) return meshRay(x + 0.5, y - 0.5, width, height, number);
    // POV-Ray 3.7 moves (x, y) to the pixel's centre as ((x + 0.5), (y - 0.5)) measured against
    // height - 1: an integer (x, y) is the centre of that pixel (verified against povray 3.7.0.10:
    // corner sampling leaves every edge off by half a pixel). (sx, sy) run from -0.5 to 0.5, y up.
    const double sx = (x + 0.5) / width - 0.5;
    const double sy = ((height - 1) - (y - 0.5)) / height - 0.5;
    const Frame f = frameOf(camera_);
    std::optional<Ray> ray;
    switch (camera_.projection) {
    case Projection::Orthographic: ray = Ray{f.location + sx * f.right + sy * f.up, f.direction}; break;
    case Projection::Fisheye: ray = fisheye(camera_, f, sx, sy); break;
    case Projection::Omnimax: ray = omnimax(f, sx, sy); break;
    case Projection::Panoramic: ray = panoramic(f, sx, sy); break;
    case Projection::UltraWideAngle: ray = ultraWideAngle(camera_, f, sx, sy); break;
    case Projection::Cylinder: ray = cylinder(camera_, f, sx, sy); break;
    case Projection::Spherical: ray = spherical(camera_, f, sx, sy); break;
    default: ray = Ray{f.location, f.direction + sx * f.right + sy * f.up}; break;
    }
    if (!ray) return ray;
    // POV-Ray bends the direction by the normal at the screen position the projection last worked
    // with; for the perspective and orthographic ones that is (sx, sy). Focal blur then starts from
    // the bent ray.
    if (camera_.normal && bendsByScreenPosition(camera_.projection))
        ray->direction = perturbedNormal(*camera_.normal, {sx, sy, 0.0}, glm::normalize(ray->direction), lookup_);
    if (lens_) return lens_->deflect(*ray, x + 0.5, y - 0.5, number);
    ray->direction = glm::normalize(ray->direction);
    return ray;
}

// The mesh camera looks out of the faces of its meshes, one face per pixel, in the pixels' order:
// distribution 0 takes ray N from mesh N, 1 numbers the faces of all meshes in a row, 2 sets the
// meshes side by side, and 3 finds the face whose uv coordinates cover the pixel. POV-Ray measures
// (x, y) after moving it to the pixel's centre, kept within the picture.
std::optional<Ray> CameraRays::meshRay(double x, double y, int width, int height, int number) const {
    const MeshCameraSetup& setup = camera_.mesh;
    if (setup.meshes.empty()) return std::nullopt;
    x = std::clamp(x, 0.0, width - 1.0);
    y = std::clamp(y, 0.0, height - 1.0);
    const int pixel = int(y) * width + int(x);
    switch (setup.distribution) {
    case 0: {
        if (number >= int(setup.meshes.size())) return std::nullopt;
        const SceneObject& mesh = *setup.meshes[std::size_t(number)];
        return pixel < faceCount(mesh) ? fromFace(mesh, pixel, nullptr) : std::nullopt;
    }
    case 1: {
        // POV-Ray 3.7 steps each further ray on by the count of all faces, so that only the first
        // ray of a pixel finds a face.
        const int face = pixel + number * facesBefore_.back();
        for (std::size_t m = 0; m < setup.meshes.size(); ++m)
            if (face < facesBefore_[m + 1]) return fromFace(*setup.meshes[m], face - facesBefore_[m], nullptr);
        return std::nullopt;
    }
    case 2: {
        const std::size_t count = setup.meshes.size();
        const std::size_t m = std::size_t(x / (double(width) / double(count)));
        const SceneObject& mesh = *setup.meshes[std::min(m, count - 1)];
        const int face = int(y) * int(unsigned(width) / unsigned(count)) + int(x);
        return face < faceCount(mesh) ? fromFace(mesh, face, nullptr) : std::nullopt;
    }
    default: return uvRay((x - 0.5) / width, 1.0 - (y + 0.5) / height);
    }
}

std::optional<Ray> CameraRays::uvRay(double u, double v) const {
    const SceneObject& object = *camera_.mesh.meshes[0];
    const MeshData& data = *std::get<Mesh>(object.shape).data;
    const auto tenth = [](double t) { return std::clamp(int(t * 10), 0, 9); };
    for (int face : uvCells_[std::size_t(tenth(u) * 10 + tenth(v))]) {
        const MeshTriangle& triangle = data.triangles[std::size_t(face)];
        const glm::dvec2 a = data.uvs[std::size_t(triangle.uvs[0])], b = data.uvs[std::size_t(triangle.uvs[1])],
                         c = data.uvs[std::size_t(triangle.uvs[2])];
        const double scale = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        const double wa = ((b.x - u) * (c.y - v) - (c.x - u) * (b.y - v)) / scale;
        const double wb = ((c.x - u) * (a.y - v) - (a.x - u) * (c.y - v)) / scale;
        const double wc = ((a.x - u) * (b.y - v) - (b.x - u) * (a.y - v)) / scale;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const glm::dvec3 weights(wa, wb, wc);
        return fromFace(object, face, &weights);
    }
    return std::nullopt;
}

// The ray out of a face: from its centroid, or from the point with barycentric `weights`, along its
// normal (the corners' normals interpolated there when the camera is smooth), moved by the camera's
// location z along it and reversed when the camera's direction z is negative, then placed by the
// mesh's transformation.
std::optional<Ray> CameraRays::fromFace(const SceneObject& object, int face, const glm::dvec3* weights) const {
    const MeshData& data = *std::get<Mesh>(object.shape).data;
    const MeshTriangle& triangle = data.triangles[std::size_t(face)];
    const glm::dvec3 a = data.vertices[std::size_t(triangle.vertices[0])];
    const glm::dvec3 b = data.vertices[std::size_t(triangle.vertices[1])];
    const glm::dvec3 c = data.vertices[std::size_t(triangle.vertices[2])];
    const glm::dvec3 flat = glm::cross(c - a, b - a);
    if (glm::dot(flat, flat) == 0) return std::nullopt;
    Ray ray{(a + b + c) / 3.0, glm::normalize(flat)};
    if (weights) {
        ray.origin = weights->x * a + weights->y * b + weights->z * c;
        if (camera_.mesh.smooth && triangle.smooth()) {
            ray.direction = weights->x * data.normals[std::size_t(triangle.normals[0])] +
                            weights->y * data.normals[std::size_t(triangle.normals[1])] +
                            weights->z * data.normals[std::size_t(triangle.normals[2])];
        }
    }
    ray.origin += camera_.location.z * ray.direction;
    if (camera_.direction.z < -kEpsilon) ray.direction = -ray.direction;
    if (!object.transform.isIdentity()) {
        ray.origin = object.transform.point(ray.origin);
        ray.direction = object.transform.normal(ray.direction);
    }
    if (glm::dot(ray.direction, ray.direction) == 0) return std::nullopt;
    ray.direction = glm::normalize(ray.direction);
    return ray;
}

BoundingBox CameraRays::origins() const {
    if (camera_.projection == Projection::MeshCamera) return {glm::dvec3(-INFINITY), glm::dvec3(INFINITY)};
    // A tenth more than the picture on every side covers anti-aliasing's samples beyond the edge.
    glm::dvec3 reach{0.0};
    const Camera& c = camera_;
    if (c.projection == Projection::Orthographic) reach = 0.6 * (glm::abs(c.right) + glm::abs(c.up));
    if (c.projection == Projection::Cylinder && c.cylinderType == 3) reach = 0.6 * glm::abs(c.up);
    if (c.projection == Projection::Cylinder && c.cylinderType == 4) reach = 0.6 * glm::abs(c.right);
    return {c.location - reach, c.location + reach};
}

}  // namespace povtrace
