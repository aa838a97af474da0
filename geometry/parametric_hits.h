#pragma once
// The parametric surface: the points (x(u, v), y(u, v), z(u, v)) over a rectangle of (u, v). A ray
// is intersected as POV-Ray intersects it, by splitting the rectangle in halves for as long as the
// box that max_gradient allows the piece's points to fill still meets the ray inside the container,
// so that the same pieces are drawn, and missed, where max_gradient is too low. POV-Ray finds one
// crossing per ray and gives the shape no inside; so does this.

#include "geometry/shape_hits.h"

#include <memory>
#include <vector>

namespace povtrace {

// Whether all three functions are there and can be evaluated.
bool parametricDrawable(const Parametric& parametric);

// precompute's table of bounds for the functions it names, to its depth; null without precompute.
std::shared_ptr<const ParametricTable> tabulateParametric(const Parametric& parametric,
                                                          const FunctionContext& context);

// The nearest crossing the search finds inside the container, when it lies in (minDistance, maxDistance).
void parametricHits(const Parametric& parametric, const Ray& ray, double minDistance, double maxDistance,
                    std::vector<LocalHit>& hits);

}  // namespace povtrace
