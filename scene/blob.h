#pragma once
// blob: a field summed from spherical and cylindrical components, drawn where it reaches the threshold.

#include "scene/copy_on_write.h"
#include "scene/texture.h"
#include "scene/transform.h"

#include <glm/vec3.hpp>

#include <memory>
#include <vector>

namespace povtrace {

// One component. Its field is strength * (1 - (d / radius)^2)^2 within radius of its centre (or of
// its axis, for a cylinder with hemispherical ends), and a negative strength subtracts.
struct BlobComponent {
    enum class Kind { Sphere, Cylinder };
    Kind kind = Kind::Sphere;
    glm::dvec3 center{0.0};  // Sphere: the centre; Cylinder: the first end
    glm::dvec3 end{0.0};     // Cylinder: the second end
    double radius = 1.0;
    double strength = 1.0;
    // A component may carry its own texture and transformations (after its own position).
    bool hasTexture = false;
    CopyOnWrite<Texture> texture;
    Transform transform;
};

// The components as the geometry module intersects them (geometry/blob_surface.h), worked out once
// when the blob is read.
struct BlobField;

struct Blob {
    double threshold = 1.0;
    std::vector<BlobComponent> components;
    bool sturm = false;
    bool hierarchy = true;  // a bounding hierarchy over the components
    std::shared_ptr<const BlobField> field;
};

}  // namespace povtrace
