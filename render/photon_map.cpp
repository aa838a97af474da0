#include "render/photon_map.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

void PhotonMap::balance(std::size_t begin, std::size_t end) {
    if (end - begin < 1) return;
    glm::dvec3 lo(1e300), hi(-1e300);
    for (std::size_t i = begin; i < end; ++i) {
        lo = glm::min(lo, photons_[i].position);
        hi = glm::max(hi, photons_[i].position);
    }
    const glm::dvec3 extent = hi - lo;
    int axis = 0;
    if (extent.y > extent[axis]) axis = 1;
    if (extent.z > extent[axis]) axis = 2;
    const std::size_t mid = (begin + end - 1) / 2;
    std::nth_element(photons_.begin() + std::ptrdiff_t(begin), photons_.begin() + std::ptrdiff_t(mid),
                     photons_.begin() + std::ptrdiff_t(end),
                     [axis](const Photon& a, const Photon& b) { return a.position[axis] < b.position[axis]; });
    photons_[mid].axis = axis;
    balance(begin, mid);
    balance(mid + 1, end);
}

void PhotonMap::search(std::size_t begin, std::size_t end, const glm::dvec3& point, const glm::dvec3* normal,
                       std::size_t maxCount, std::vector<std::pair<double, const Photon*>>& heap, double& limit) const {
    if (begin >= end) return;
    const std::size_t mid = (begin + end - 1) / 2;
    const Photon& photon = photons_[mid];
    const int axis = photon.axis;
    const double delta = point[axis] - photon.position[axis];
    if (delta * delta < limit) {
        const glm::dvec3 offset = photon.position - point;
        double d2 = glm::dot(offset, offset);
        if (normal) d2 += std::fabs(glm::dot(*normal, offset)) * d2 * 16.0;
        if (d2 < limit) {
            heap.emplace_back(d2, &photon);
            std::push_heap(heap.begin(), heap.end());
            if (heap.size() > maxCount) {
                std::pop_heap(heap.begin(), heap.end());
                heap.pop_back();
            }
            if (heap.size() == maxCount) limit = heap.front().first;
        }
    }
    const double reach = std::sqrt(limit);
    // The side the point is on first: it shrinks the limit soonest.
    if (delta < 0.0) {
        if (point[axis] - reach < photon.position[axis]) search(begin, mid, point, normal, maxCount, heap, limit);
        if (point[axis] + std::sqrt(limit) > photon.position[axis]) search(mid + 1, end, point, normal, maxCount, heap, limit);
    } else {
        if (point[axis] + reach > photon.position[axis]) search(mid + 1, end, point, normal, maxCount, heap, limit);
        if (point[axis] - std::sqrt(limit) < photon.position[axis]) search(begin, mid, point, normal, maxCount, heap, limit);
    }
}

GatheredPhotons PhotonMap::gather(const glm::dvec3& point, double maxRadius, int maxCount, const glm::dvec3* normal) const {
    GatheredPhotons found;
    found.radius = maxRadius;
    if (photons_.empty() || maxCount <= 0) return found;
    std::vector<std::pair<double, const Photon*>> heap;
    heap.reserve(std::size_t(maxCount) + 1);
    double limit = maxRadius * maxRadius;
    search(0, photons_.size(), point, normal, std::size_t(maxCount), heap, limit);
    // A full set shrinks the disc to its farthest photon; a partial one keeps the whole radius.
    found.radius = std::sqrt(limit);
    found.photons.reserve(heap.size());
    for (const auto& [d2, photon] : heap) found.photons.push_back(photon);
    return found;
}

GatheredPhotons PhotonMap::gatherAdaptive(const glm::dvec3& point, const glm::dvec3& normal,
                                          const PhotonSettings& settings) const {
    double size = gatherRadius_;
    GatheredPhotons best = gather(point, size, settings.gatherMax, &normal);
    const auto density = [](const GatheredPhotons& g) {
        return g.radius > 0.0 ? double(g.photons.size()) / (g.radius * g.radius) : 0.0;
    };
    double previous = std::max(density(best), 1e-16);
    for (int step = 1; int(best.photons.size()) < settings.gatherMin && step < gatherSteps_; ++step) {
        size += 2.0 * gatherRadius_;
        GatheredPhotons wider = gather(point, size, settings.gatherMax, &normal);
        const double now = density(wider);
        const int n = int(wider.photons.size());
        if ((now - previous) / previous >= settings.expandTolerance && !(n < settings.expandMin && n > 0)) break;
        previous = std::max(now, 1e-16);
        best = std::move(wider);
    }
    return best;
}

void PhotonMap::build(const PhotonSettings& settings) {
    balance(0, photons_.size());
    gatherRadius_ = settings.gatherRadius;
    if (photons_.empty()) return;
    if (gatherRadius_ <= 0.0) {
        // Sample one photon in 20 (100 to 1000 of them), evenly through the map rather than at random
        // as POV-Ray does: the same photons whatever the threads.
        const std::size_t n = photons_.size();
        const std::size_t samples = std::clamp<std::size_t>(n / 20, 100, 1000);
        const auto sampleAt = [&](std::size_t i) { return photons_[(i * n) / samples % n].position; };
        double sum = 0.0;
        for (std::size_t i = 0; i < samples; ++i) {
            const GatheredPhotons g = gather(sampleAt(i), 1e7, settings.gatherMax);
            sum += g.radius > 0.0 ? double(g.photons.size()) / (M_PI * g.radius * g.radius) : (i > 0 ? sum / double(i) : 0.0);
        }
        const double average = sum / double(samples);
        gatherRadius_ = average > 0.0 ? std::sqrt(settings.gatherMax / (average * M_PI)) : 1.0;
        int thinner = 0;
        for (std::size_t i = 0; i < samples; ++i) {
            const GatheredPhotons g = gather(sampleAt(i), gatherRadius_, settings.gatherMax);
            if (g.radius <= 0.0) continue;
            const double d = double(g.photons.size()) / (M_PI * g.radius * g.radius);
            if (d < 0.7 * average && d > 0.05 * average) ++thinner;
        }
        gatherRadius_ *= 1.0 + 20.0 * double(thinner) / double(samples);
    }
    gatherRadius_ *= settings.gatherRadiusMultiplier;
}

glm::dvec3 photonDensity(const GatheredPhotons& gathered) {
    glm::dvec3 sum(0.0);
    for (const Photon* photon : gathered.photons) sum += photon->color;
    if (gathered.radius <= 0.0) return glm::dvec3(0.0);
    return sum / (M_PI * gathered.radius * gathered.radius);
}

}  // namespace povtrace
