// Patterns of random cells: cells (a random value per unit cube) and crackle (the distances to the
// nearest random points, one point per unit cube, a Voronoi diagram), as POV-Ray 3.7 computes them.
//
// Crackle's points around a cube come from texture/crackle_neighbourhood.h, which keeps the last
// cube's, as POV-Ray caches them between lookups.

#include "scene/noise.h"
#include "texture/crackle_neighbourhood.h"
#include "texture/pattern_functions.h"
#include "texture/pattern_random.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

// The distance measure of crackle's `metric`, before its root is taken: squared for 2, the sum of
// the coordinates for 1, the sum of their powers otherwise.
struct Metric {
    double exponent;
    double operator()(const glm::dvec3& d) const {
        if (exponent == 2.0) return d.x * d.x + d.y * d.y + d.z * d.z;
        if (exponent == 1.0) return std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z);
        return std::pow(std::fabs(d.x), exponent) + std::pow(std::fabs(d.y), exponent) + std::pow(std::fabs(d.z), exponent);
    }
    double offset(double o) const {
        if (exponent == 2.0) return o * o;
        if (exponent == 1.0) return o;
        return std::pow(o, exponent);
    }
    double root(double sum) const {
        if (exponent == 2.0) return std::sqrt(sum);
        if (exponent == 1.0) return sum;
        return std::pow(sum, 1.0 / exponent);
    }
};

}  // namespace

double cellsPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) {
    const int x = int(std::floor(p.x + kEpsilon)), y = int(std::floor(p.y + kEpsilon)), z = int(std::floor(p.z + kEpsilon));
    return std::min(patternRandom(std::size_t(hashCell(x, y, z))), 1.0);
}

double cracklePattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    const CrackleParameters& crackle = pattern.parameters->crackle;
    const Metric metric{crackle.metric};
    // floor, not POV-Ray's FLOOR, so that the cells do not mirror about 0.
    const glm::ivec3 cube{int(std::floor(p.x - kEpsilon)), int(std::floor(p.y - kEpsilon)), int(std::floor(p.z - kEpsilon))};
    const auto& points = crackleNeighbourhood(cube);
    auto pointOf = [&](std::size_t i) { return points[i]; };

    // The three smallest distances, kept in order, and which point is nearest.
    double d[3];
    for (std::size_t i = 0; i < 3; ++i) d[i] = metric(pointOf(i) - p);
    std::size_t nearest = 0;
    if (d[1] < d[0]) std::swap(d[0], d[1]), nearest = 1;
    if (d[2] < d[0]) std::swap(d[0], d[2]), nearest = 2;
    if (d[2] < d[1]) std::swap(d[1], d[2]);
    for (std::size_t i = 3; i < points.size(); ++i) {
        const double sum = metric(pointOf(i) - p);
        if (sum < d[0]) {
            d[2] = d[1];
            d[1] = d[0];
            d[0] = sum;
            nearest = i;
        } else if (sum < d[1]) {
            d[2] = d[1];
            d[1] = sum;
        } else if (sum < d[2]) {
            d[2] = sum;
        }
    }
    if (crackle.offset != 0.0)
        for (double& sum : d) sum += metric.offset(crackle.offset);

    double value;
    if (crackle.solid) {
        value = noise(pointOf(nearest), lookup.noiseGenerator);
    } else {
        const glm::dvec3& form = crackle.form;
        value = form.x * metric.root(d[0]) + form.y * metric.root(d[1]) + form.z * metric.root(d[2]);
    }
    return std::max(std::min(value, 1.0), 0.0);
}

}  // namespace povtrace
