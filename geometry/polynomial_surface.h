#pragma once
// POV-Ray's algebraic surfaces (poly, cubic, quartic, polynomial): the points where a polynomial of
// x, y and z is zero, its inside where the polynomial is below zero. A ray's crossings are the roots
// of the polynomial in t that substituting the ray gives, found as POV-Ray finds them, so that its
// pictures (their artefacts included) come out the same.

#include "geometry/ray.h"
#include "scene/shape.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

struct LocalHit;

// The polynomial along origin + t direction, highest power of t first (order + 1 coefficients),
// expanded term by term in POV-Ray's order.
std::vector<double> rayPolynomial(const Polynomial& polynomial, const glm::dvec3& origin, const glm::dvec3& direction);

// The polynomial's value at p.
double polynomialValue(const Polynomial& polynomial, const glm::dvec3& p);

// Its gradient at p: the outward normal of the surface (any length).
glm::dvec3 polynomialGradient(const Polynomial& polynomial, const glm::dvec3& p);

// Every crossing in (minDistance, maxDistance).
void polynomialHits(const Polynomial& polynomial, const Ray& ray, double minDistance, double maxDistance,
                    std::vector<LocalHit>& hits);

// POV-Ray counts points where the value is below a small positive tolerance as inside, so the
// surface itself is inside too.
bool polynomialInside(const Polynomial& polynomial, const glm::dvec3& p);

}  // namespace povtrace
