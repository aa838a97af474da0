#pragma once
// The camera as POV-Ray 3.7 leaves it after parsing: a location and three spanning vectors.
// A primary ray leaves `location` along direction + x*right + y*up for x, y in [-0.5, 0.5].

#include "scene/normal.h"

#include <glm/vec3.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace povtrace {

struct SceneObject;

enum class Projection {
    Perspective,
    Orthographic,
    Fisheye,
    UltraWideAngle,
    Omnimax,
    Panoramic,
    Cylinder,  // cylinderType 1 to 4
    Spherical,
    MeshCamera,
};

// aperture (not 0) and blur_samples turn focal blur on (render/focal_blur.h). POV-Ray's defaults.
struct FocalBlur {
    double aperture = 0.0;
    int minSamples = 0;  // blur_samples [MIN,] MAX
    int maxSamples = 0;
    std::optional<glm::dvec3> focalPoint;
    // From the location to the focal plane: to focal_point if given (before the camera's
    // transformations), else the direction's length; 1 where that is 0.
    double focalDistance = 1.0;
    double confidence = 0.9;
    double variance = 1.0 / 10000.0;
};

// mesh_camera { rays_per_pixel distribution [max_distance] MESH... } [smooth].
struct MeshCameraSetup {
    int raysPerPixel = 1;
    int distribution = 0;
    double maxDistance = 0.0;  // 0: no limit
    bool smooth = false;
    std::vector<std::shared_ptr<const SceneObject>> meshes;
};

struct Camera {
    Projection projection = Projection::Perspective;
    int cylinderType = 1;
    glm::dvec3 location{0, 0, 0};
    glm::dvec3 direction{0, 0, 1};
    glm::dvec3 up{0, 1, 0};
    glm::dvec3 right{1.33, 0, 0};  // POV-Ray's default, not 4/3
    glm::dvec3 sky{0, 1, 0};
    glm::dvec3 lookAt{0, 0, 1};  // the last look_at given (an orthographic camera's size depends on it)
    // angle as written (degrees); the projections beyond perspective read it at render time.
    double angle = 0.0;          // 0: not given
    double verticalAngle = 0.0;  // spherical: 0 means half the horizontal angle
    FocalBlur blur;
    MeshCameraSetup mesh;
    // normal { }: bends each ray's direction as a surface normal would be bent, the pattern looked up
    // at the ray's screen position (x, y from -0.5 to 0.5, z 0).
    std::optional<Normal> normal;
};

}  // namespace povtrace
