#pragma once
// Follows one ray into the scene and returns the colour it brings back: the nearest surface, shaded by
// its finish under each light that reaches it, or the background.

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "scene/scene.h"
#include "texture/lookup_settings.h"

#include <glm/vec4.hpp>

#include <vector>

namespace povtrace {

class Tracer {
public:
    explicit Tracer(const Scene& scene);

    // RGB in working space and alpha (1 where a surface was hit or the background is opaque).
    glm::dvec4 trace(const Ray& ray) const;

private:
    struct Hit {
        const SceneObject* object = nullptr;
        double distance = 0.0;
        glm::dvec3 normal{0.0};
    };
    bool nearestHit(const Ray& ray, Hit& hit) const;
    bool inShadow(const glm::dvec3& point, const LightSource& light) const;
    glm::dvec3 shade(const Ray& ray, const Hit& hit) const;

    const Scene& scene_;
    // The objects drawn, each with its bounding box: a ray that misses the box skips the object.
    struct Drawn {
        const SceneObject* object;
        BoundingBox box;
    };
    std::vector<Drawn> drawn_;
    LookupSettings lookup_;  // the scene's gamma, for looking images up
};

// The ray through image position (x, y), in pixels from the top-left corner of the picture.
Ray primaryRay(const Camera& camera, double x, double y, int width, int height);

}  // namespace povtrace
