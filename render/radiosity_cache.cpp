#include "render/radiosity_cache.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {
// POV-Ray's constants: a sample this close is at the point itself; an old sample a little in front of
// the point still counts (fading out between 0 and this), one further in front may shadow it.
constexpr double kSamePointDistance = 1e-6;
constexpr double kInFrontLimit = -0.05;
constexpr double kNegligibleWeight = 1e-3;

std::int64_t cellIndex(double coordinate, double cellSize) { return std::int64_t(std::floor(coordinate / cellSize)); }
}  // namespace

double reuseWeight(const RadiositySample& sample, const glm::dvec3& point, const glm::dvec3& normal,
                   double errorBound, bool smooth) {
    const glm::dvec3 delta = point - sample.point;
    const double distance = glm::length(delta);
    double radius = sample.harmonicMeanDistance;
    if (distance >= radius * errorBound) return 0.0;
    const bool apart = distance > kSamePointDistance;
    glm::dvec3 towards(0.0);
    if (apart) {
        towards = delta / distance;
        // Towards the nearest surface the sample saw, its reach shrinks to that surface's distance:
        // the light there changes fastest.
        const double cosNearest = glm::dot(sample.toNearest, towards);
        if (cosNearest > 0.0) radius = cosNearest * sample.nearestDistance + (1.0 - cosNearest) * radius;
    }
    if (distance >= radius * errorBound) return 0.0;
    const double error = distance / radius + 2.0 * std::sqrt(std::fabs(1.0 - glm::dot(normal, sample.normal)));
    if (error >= errorBound) return 0.0;
    double inFront = 1.0;
    if (apart) {
        const glm::dvec3 half = normal + sample.normal;
        inFront = glm::dot(towards, half) / glm::length(half);
    }
    if (inFront <= kInFrontLimit) return 0.0;
    const double t = error / errorBound;
    double weight;
    if (!smooth) weight = 1.0 - t;
    else if (t < 0.5) weight = 1.0 - 2.0 * t * t;
    else weight = 2.0 * (1.0 - t) * (1.0 - t);
    if (inFront <= 0.0) weight *= 1.0 - inFront / kInFrontLimit;
    if (weight <= kNegligibleWeight) return 0.0;
    return weight * sample.quality;
}

std::size_t RadiosityCache::CellHash::operator()(const CellKey& k) const {
    std::uint64_t h = (std::uint64_t(k.bounce) << 32 ^ std::uint64_t(std::uint32_t(k.level))) * 0x9E3779B97F4A7C15ull;
    for (std::int64_t v : {k.x, k.y, k.z}) h = (h ^ std::uint64_t(v)) * 0xBF58476D1CE4E5B9ull + (h >> 29);
    return std::size_t(h);
}

void RadiosityCache::add(const RadiositySample& sample, double reach) {
    const int level = int(std::ceil(std::log2(std::max(2.0 * reach, 1e-9))));
    const double cell = std::ldexp(1.0, level);
    const auto index = std::uint32_t(samples_.size());
    samples_.push_back(sample);
    reaches_.push_back(reach);
    cells_[{sample.bounce, level, cellIndex(sample.point.x, cell), cellIndex(sample.point.y, cell),
            cellIndex(sample.point.z, cell)}]
        .push_back(index);
    if (levels_.size() <= std::size_t(sample.bounce)) levels_.resize(std::size_t(sample.bounce) + 1);
    std::vector<int>& levels = levels_[std::size_t(sample.bounce)];
    if (!std::binary_search(levels.begin(), levels.end(), level))
        levels.insert(std::upper_bound(levels.begin(), levels.end(), level), level);
}

void RadiosityCache::accumulate(const glm::dvec3& point, const glm::dvec3& normal, double errorBound, int bounce,
                                bool smooth, RadiosityReuse& sums) const {
    if (bounce < 0 || std::size_t(bounce) >= levels_.size()) return;
    for (int level : levels_[std::size_t(bounce)]) {
        // A sample within half a cell of the point lies in one of the two cells along each axis
        // whose boundary is nearest the point.
        const double cell = std::ldexp(1.0, level);
        const std::int64_t cx = cellIndex(point.x - 0.5 * cell, cell), cy = cellIndex(point.y - 0.5 * cell, cell),
                           cz = cellIndex(point.z - 0.5 * cell, cell);
        for (std::int64_t dz = 0; dz <= 1; ++dz)
            for (std::int64_t dy = 0; dy <= 1; ++dy)
                for (std::int64_t dx = 0; dx <= 1; ++dx) {
                    const auto found = cells_.find({bounce, level, cx + dx, cy + dy, cz + dz});
                    if (found == cells_.end()) continue;
                    for (std::uint32_t i : found->second) {
                        const RadiositySample& sample = samples_[i];
                        const double w = reuseWeight(sample, point, normal, errorBound, smooth && sample.bounce == 0);
                        if (w <= 0.0) continue;
                        sums.weight += w;
                        sums.illuminance += w * sample.illuminance;
                    }
                }
    }
}

RadiosityReuse RadiosityCache::find(const glm::dvec3& point, const glm::dvec3& normal, double errorBound, int bounce,
                                    bool smooth) const {
    RadiosityReuse sums;
    accumulate(point, normal, errorBound, bounce, smooth, sums);
    if (sums.weight > 0.0) sums.illuminance /= sums.weight;
    return sums;
}

void RadiosityCache::append(const RadiosityCache& other) {
    for (std::size_t i = 0; i < other.samples_.size(); ++i) add(other.samples_[i], other.reaches_[i]);
}

void RadiosityCache::clear() {
    samples_.clear();
    reaches_.clear();
    cells_.clear();
    levels_.clear();
}

}  // namespace povtrace
