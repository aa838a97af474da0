#pragma once
// Primary rays: where each projection of POV-Ray 3.7 sends the rays through a point of the picture.

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "render/focal_blur.h"
#include "scene/camera.h"
#include "texture/lookup_settings.h"

#include <array>
#include <optional>
#include <vector>

namespace povtrace {

class CameraRays {
public:
    // `lookup`: the scene's settings, for the patterns of the camera's normal.
    explicit CameraRays(const Camera& camera, const LookupSettings& lookup = {});

    // How many rays each sample traces and averages: a mesh camera's rays per pixel, else one.
    int raysPerSample() const { return raysPerSample_; }

    // The camera's focal blur, if it blurs: then a sample is the lens's pixel, and ray `number` leaves
    // from the lens's point `number`.
    const FocalBlurLens* lens() const { return lens_ ? &*lens_ : nullptr; }

    // Ray `number` through image position (x, y), in pixels from the top-left corner of the picture,
    // or none where the projection sees nothing (outside a fisheye's circle, beyond a mesh camera's
    // faces). A sample none of whose rays is traced stays transparent black, as in POV-Ray.
    std::optional<Ray> operator()(double x, double y, int width, int height, int number = 0) const;

    // A box around every origin these rays have: the camera's location, the strip or rectangle the
    // orthographic and the cylinder 3 and 4 projections spread their origins over, or everywhere for
    // a mesh camera.
    BoundingBox origins() const;

private:
    std::optional<Ray> meshRay(double x, double y, int width, int height, int number) const;
    std::optional<Ray> fromFace(const SceneObject& mesh, int face, const glm::dvec3* point) const;
    std::optional<Ray> uvRay(double u, double v) const;

    const Camera& camera_;
    LookupSettings lookup_;
    int raysPerSample_ = 1;
    std::optional<FocalBlurLens> lens_;
    // Mesh camera: the faces before each mesh (a running count), and for distribution 3 the faces
    // whose uv box meets each tenth of u by each tenth of v, in face order.
    std::vector<int> facesBefore_;
    std::array<std::vector<int>, 100> uvCells_;
};

}  // namespace povtrace
