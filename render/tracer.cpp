#include "render/tracer.h"

#include "geometry/intersect.h"
#include "render/gamma.h"
#include "texture/pigment_color.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace povtrace {

namespace {
// Hits closer than this to a ray's origin are the surface the ray left, not a new one.
constexpr double kMinHitDistance = 1e-6;
// Shadow rays start this far along, so that a surface does not shadow itself through rounding.
constexpr double kShadowTolerance = 1e-3;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

Ray primaryRay(const Camera& camera, double x, double y, int width, int height) {
    // Screen coordinates from -0.5 to 0.5, y up.
    // POV-Ray 3.7 moves (x, y) to the pixel's centre as ((x + 0.5), (y - 0.5)) measured against
    // height - 1: an integer (x, y) is the centre of that pixel (verified against povray 3.7.0.10:
    // corner sampling leaves every edge off by half a pixel).
    const double px = x + 0.5;
    const double py = y - 0.5;
    const double sx = px / width - 0.5;
    const double sy = ((height - 1) - py) / height - 0.5;
    if (camera.projection == Projection::Orthographic)
        return {camera.location + sx * camera.right + sy * camera.up, glm::normalize(camera.direction)};
    return {camera.location, glm::normalize(camera.direction + sx * camera.right + sy * camera.up)};
}

Tracer::Tracer(const Scene& scene) : scene_(scene) {
    // What the renderer draws so far: every object the geometry module intersects through and
    // through. The parser reports the rest as not rendered.
    for (const SceneObject& object : scene.objects) {
        if (!renderable(object)) continue;
        BoundingBox box = bounds(object);
        // POV-Ray's boxes are kept in single precision: a margin covers their rounding.
        const glm::dvec3 margin = 1e-5 * (glm::abs(box.minimum) + glm::abs(box.maximum)) + 1e-9;
        drawn_.push_back({&object, {box.minimum - margin, box.maximum + margin}});
    }
    const GammaPolicy gamma = gammaPolicy(scene);
    lookup_.gammaHandling = gamma.enabled;
    lookup_.workingGamma = gamma.workingGamma;
}

namespace {

// Whether the ray passes through the box within (0, maxDistance): slabs, as for a box shape.
bool mayHit(const BoundingBox& box, const Ray& ray, double maxDistance) {
    if (box.maximum.x >= kUnboundedExtent || box.minimum.x <= -kUnboundedExtent) return true;
    double tNear = 0, tFar = maxDistance;
    for (int axis = 0; axis < 3; ++axis) {
        const double d = ray.direction[axis], o = ray.origin[axis];
        if (d == 0) {
            if (o < box.minimum[axis] || o > box.maximum[axis]) return false;
            continue;
        }
        double t1 = (box.minimum[axis] - o) / d, t2 = (box.maximum[axis] - o) / d;
        if (t1 > t2) std::swap(t1, t2);
        tNear = std::max(tNear, t1);
        tFar = std::min(tFar, t2);
        if (tNear > tFar) return false;
    }
    return true;
}

}  // namespace

bool Tracer::nearestHit(const Ray& ray, Hit& hit) const {
    double nearest = kInfinity;
    for (const Drawn& drawn : drawn_) {
        if (!mayHit(drawn.box, ray, nearest)) continue;
        if (auto found = povtrace::nearestHit(*drawn.object, ray, kMinHitDistance, nearest)) {
            nearest = found->distance;
            hit = {drawn.object, found->distance, found->normal};
        }
    }
    return hit.object != nullptr;
}

bool Tracer::inShadow(const glm::dvec3& point, const LightSource& light) const {
    const glm::dvec3 toLight = light.position - point;
    const double distance = glm::length(toLight);
    const Ray ray{point, toLight / distance};
    for (const Drawn& drawn : drawn_) {
        if (mayHit(drawn.box, ray, distance) && povtrace::nearestHit(*drawn.object, ray, kShadowTolerance, distance))
            return true;
    }
    return false;
}

glm::dvec3 Tracer::shade(const Ray& ray, const Hit& hit) const {
    const Texture& texture = hit.object->texture.top();
    const glm::dvec3 point = ray.at(hit.distance);
    const glm::dvec3 pigment = pigmentColor(texture.pigment, point, lookup_).rgb;
    // Light falls on the side of the surface the ray came from.
    glm::dvec3 normal = hit.normal;
    if (glm::dot(normal, ray.direction) > 0) normal = -normal;

    glm::dvec3 color = pigment * texture.finish.ambient * scene_.globals.ambientLight;
    for (const LightSource& light : scene_.lights) {
        const glm::dvec3 toLight = glm::normalize(light.position - point);
        const double cosine = glm::dot(normal, toLight);
        if (cosine <= 0 || inShadow(point, light)) continue;
        color += pigment * light.color.rgb * (texture.finish.diffuse * cosine);
    }
    return color;
}

glm::dvec4 Tracer::trace(const Ray& ray) const {
    Hit hit;
    if (!nearestHit(ray, hit)) {
        const Color& background = scene_.background;
        return {background.rgb, 1.0 - background.transmit};
    }
    return {shade(ray, hit), 1.0};
}

}  // namespace povtrace
