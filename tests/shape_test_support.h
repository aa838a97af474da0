#pragma once
// What the shape tests share: a primitive's hits in order of distance, an object's hit distances in
// order, and directions compared whatever their lengths.

#include "geometry/intersect.h"
#include "geometry/shape_hits.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace povtrace {

// Every hit of the primitive beyond 1e-9 along the ray, nearest first.
inline std::vector<LocalHit> sortedHits(const Shape& shape, const Ray& ray) {
    std::vector<LocalHit> hits;
    shapeHits(shape, ray, 1e-9, INFINITY, hits);
    std::sort(hits.begin(), hits.end(), [](const LocalHit& a, const LocalHit& b) { return a.distance < b.distance; });
    return hits;
}

// The distances of the object's hits (CSG, transformations and clipping applied), nearest first.
inline std::vector<double> hitDistances(const SceneObject& object, const Ray& ray) {
    std::vector<SurfaceHit> hits;
    allHits(object, ray, 1e-9, INFINITY, hits);
    std::vector<double> result;
    for (const SurfaceHit& hit : hits) result.push_back(hit.distance);
    std::sort(result.begin(), result.end());
    return result;
}

// Both normalised, then compared component by component.
inline void expectDirection(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = 1e-9) {
    const glm::dvec3 a = glm::normalize(actual), e = glm::normalize(expected);
    EXPECT_NEAR(a.x, e.x, tolerance);
    EXPECT_NEAR(a.y, e.y, tolerance);
    EXPECT_NEAR(a.z, e.z, tolerance);
}

}  // namespace povtrace
