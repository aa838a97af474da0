#pragma once
// POV-Ray's blob: the surface where a field summed from components reaches the threshold. Each
// component's field, strength (1 - d^2 / radius^2)^2, is a quartic in t along a ray, so between the
// points where components start and stop reaching the ray the sum is one quartic, solved as POV-Ray
// solves it, interval by interval; the pictures (their rounding included) follow POV-Ray's.

#include "geometry/ray.h"
#include "scene/blob.h"
#include "scene/transform.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

struct LocalHit;

// POV-Ray's blob elements: a cylinder component is a cylinder and two hemispheres at its ends, a
// sphere with its own transformation an ellipsoid. Fields are c0 d^4 + c1 d^2 + c2 within the radius.
struct BlobElement {
    enum class Kind { Sphere, Ellipsoid, BaseHemisphere, ApexHemisphere, Cylinder };
    Kind kind = Kind::Sphere;
    glm::dvec3 center{0.0};  // Sphere and Ellipsoid: in the blob's (or, for an ellipsoid, its own) space
    double radiusSquared = 1.0;
    double length = 0.0;     // Cylinder and hemispheres: the axis runs from 0 to this along z
    double c[3] = {0, 0, 0};
    Transform frame;         // the element's space to the blob's (identity for a Sphere)
};

struct BlobField {
    double threshold = 1.0;
    std::vector<BlobElement> elements;
};

// The elements of the blob's components, in POV-Ray's order.
BlobField blobField(const Blob& blob);

// The field's value at p, in the blob's space.
double blobFieldValue(const BlobField& field, const glm::dvec3& p);

// Every crossing in (minDistance, maxDistance), with POV-Ray's normal (the field's falling gradient).
void blobHits(const Blob& blob, const Ray& ray, double minDistance, double maxDistance, std::vector<LocalHit>& hits);

// Inside where the field exceeds the threshold (less a hair, as POV-Ray has it).
bool blobInside(const Blob& blob, const glm::dvec3& p);

}  // namespace povtrace
