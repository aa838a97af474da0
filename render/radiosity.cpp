#include "render/radiosity.h"

#include "geometry/per_thread.h"
#include "render/finish_terms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace povtrace {

namespace {
// POV-Ray's constants: how close to +-Y a normal may be for the directions to be used as they are,
// the reuse weight below which the error bound widens, and the least weight of a gathering ray.
constexpr double kAxisTolerance = 1e-3;
constexpr double kWeightErrorBoundOffset = 0.25;
constexpr double kWeightEpsilon = 1e-10;
constexpr double kNearestDistanceFloor = 1e-4;  // of the greatest reuse distance: nearer, the rays were unreliable
constexpr int kMaxBounces = 20;

// What POV-Ray carries on its trace ticket, per thread: the quality of what the rays traced so far
// reused, where each bounce depth is in its cycle through the directions, and the block's samples.
struct ThreadState {
    const void* owner = nullptr;
    double quality = 1.0;
    std::array<std::size_t, kMaxBounces> nextDirection{};
    RadiosityCache blockCache;
};

ThreadState& threadState(const void* owner) {
    ThreadState& state = perThread<ThreadState>();
    if (state.owner != owner) {
        state.owner = owner;
        state.quality = 1.0;
        state.nextDirection.fill(0);
        state.blockCache.clear();
    }
    return state;
}

// An orthonormal frame whose Y is `normal`, as POV-Ray builds it (X across the normal and Z, or
// across Y where the normal is close to Z).
struct Frame {
    glm::dvec3 x, y, z;
};
Frame frameAround(const glm::dvec3& normal) {
    const glm::dvec3 off = std::fabs(normal.z) > 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    const glm::dvec3 x = glm::normalize(glm::cross(normal, off));
    return {x, normal, glm::normalize(glm::cross(x, normal))};
}

glm::dvec3 toWorld(const Frame& frame, const glm::dvec3& v) {
    if (frame.y.y > 1.0 - kAxisTolerance) return v;
    if (frame.y.y < -1.0 + kAxisTolerance) return -v;
    return frame.x * v.x + frame.y * v.y + frame.z * v.z;
}

bool similar(const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 d = glm::abs(a - b);
    return d.x < 1e-10 && d.y < 1e-10 && d.z < 1e-10;
}
}  // namespace

std::vector<RadiosityBounce> radiosityBounces(const RadiositySettings& settings) {
    std::vector<RadiosityBounce> bounces(std::size_t(std::clamp(settings.recursionLimit, 1, kMaxBounces)));
    for (std::size_t depth = 0; depth < bounces.size(); ++depth) {
        RadiosityBounce& b = bounces[depth];
        const double d = double(depth);
        // Each bounce counts for less: half the rays (at least 5), twice the error and the spacing.
        b.raysPerSample = std::max(5, int(settings.count * std::pow(0.5, d)));
        b.reuseCount = depth == 0 ? settings.nearestCount : depth == 1 ? std::min(2, settings.nearestCount) : 1;
        b.errorBoundFactor = std::pow(2.0, d);
        b.minReuseFactor = settings.minimumReuse * std::pow(2.0, d);
        b.maxReuseFactor = settings.maximumReuse * std::pow(2.0, d);
        b.octreeOverfill = depth == 0 ? 1.0 : 8.0;
        b.traceLevel = int(1.5 * (d + 1.0));
        b.weight = std::pow(0.5 * settings.brightness, d + 1.0);
    }
    return bounces;
}

Radiosity::Radiosity(const RadiositySettings& settings, const glm::dvec3& camera, int maxTraceLevel)
    : settings_(settings), camera_(camera), maxTraceLevel_(maxTraceLevel), bounces_(radiosityBounces(settings)),
      directions_(std::size_t(std::max(settings.directionPoolSize, 1))) {}

void Radiosity::beginBlock() const {
    ThreadState& state = threadState(this);
    state.nextDirection.fill(0);
    state.blockCache.clear();
}

RadiosityCache Radiosity::takeBlockSamples() const {
    RadiosityCache& cache = threadState(this).blockCache;
    RadiosityCache taken = std::move(cache);
    cache.clear();
    return taken;
}

void Radiosity::endPass(const std::vector<RadiosityCache>& blocks) {
    for (const RadiosityCache& block : blocks) shared_.append(block);
}

glm::dvec3 Radiosity::ambient(const glm::dvec3& point, const glm::dvec3& rawNormal, const glm::dvec3& layerNormal,
                              double weight, int bounce, const TraceGatherRay& trace) const {
    const RadiosityBounce& settings = bounces_[std::size_t(bounce)];
    const glm::dvec3 normal = settings_.normal ? layerNormal : rawNormal;
    double errorBound = settings_.errorBound * (final_ ? 1.0 : settings_.lowErrorFactor);
    if (weight < kWeightErrorBoundOffset) errorBound += kWeightErrorBoundOffset - weight;
    errorBound *= settings.errorBoundFactor;

    ThreadState& state = threadState(this);
    RadiosityReuse sums;
    shared_.accumulate(point, normal, errorBound, bounce, final_, sums);
    state.blockCache.accumulate(point, normal, errorBound, bounce, final_, sums);
    double reuse = sums.weight;
    glm::dvec3 light = reuse > 0.0 ? sums.illuminance / reuse : glm::dvec3(0.0);

    const bool enough = reuse * 4.0 >= settings.reuseCount || (final_ && !settings_.alwaysSample && reuse > 0.0);
    if (!enough) {
        glm::dvec3 gathered;
        const double quality = gather(point, rawNormal, normal, bounce, trace, gathered);
        light = reuse > 0.0 ? (light * reuse + gathered * quality) / (reuse + quality) : gathered;
        reuse += quality;
    }
    state.quality = std::min(4.0 * reuse / settings.reuseCount, state.quality);

    light = light * (1.0 - settings_.grayThreshold) + settings_.grayThreshold * greyscale(light);
    return light * settings_.brightness;
}

double Radiosity::gather(const glm::dvec3& point, const glm::dvec3& rawNormal, const glm::dvec3& normal, int bounce,
                         const TraceGatherRay& trace, glm::dvec3& illuminance) const {
    const RadiosityBounce& settings = bounces_[std::size_t(bounce)];
    ThreadState& state = threadState(this);
    const double toEye = glm::length(camera_ - point);
    const double minimumDistance = toEye * settings.minReuseFactor;
    const double maximumDistance = toEye * settings.maxReuseFactor;
    const std::size_t rays = std::min<std::size_t>(std::size_t(settings.raysPerSample), directions_.size());
    const double savedQuality = state.quality;

    GatherRay gatherRay;
    gatherRay.bounce = bounce + 1;
    gatherRay.traceLevel = settings.traceLevel;
    gatherRay.maxTraceLevel = std::max(maxTraceLevel_, settings.traceLevel + 1);
    gatherRay.adcBailout = settings_.adcBailout;
    gatherRay.weight = std::max(settings_.adcBailout + kWeightEpsilon, settings.weight);
    gatherRay.ray.origin = point;

    // Directions about the perturbed normal must not go below the surface; where too few of them
    // are found, the rest go about the raw normal.
    bool aboutRaw = similar(rawNormal, normal);
    Frame frame = frameAround(aboutRaw ? rawNormal : normal);
    std::size_t& next = state.nextDirection[std::size_t(bounce)];
    std::size_t triesLeft = aboutRaw ? directions_.size() : std::min(rays * 5, directions_.size());

    glm::dvec3 sum(0.0), towardsNearest(0.0);
    double qualitySum = 0.0, inverseDistanceSum = 0.0, nearest = std::numeric_limits<double>::max();
    std::size_t shot = 0, shotAboutRaw = 0;
    for (std::size_t i = 0; i < rays; ++i) {
        bool found = false;
        glm::dvec3 direction;
        for (;;) {
            while (triesLeft > 0 && !found) {
                direction = toWorld(frame, directions_[next]);
                next = (next + 1) % directions_.size();
                --triesLeft;
                found = aboutRaw || glm::dot(direction, rawNormal) > 0.0;
            }
            if (found || aboutRaw) break;
            aboutRaw = true;
            frame = frameAround(rawNormal);
            triesLeft = directions_.size();
        }
        if (!found) break;
        ++shot;
        if (aboutRaw) ++shotAboutRaw;
        state.quality = 1.0;
        gatherRay.ray.direction = direction;
        const Gathered seen = trace(gatherRay);
        const double quality = state.quality;
        glm::dvec3 color = seen.color;
        const double brightest = std::max({color.r, color.g, color.b});
        if (settings_.maxSample > 0.0 && brightest > settings_.maxSample) color *= settings_.maxSample / brightest;
        qualitySum += quality;
        sum += color * quality;
        const double distance = std::min(seen.distance, std::numeric_limits<double>::max());
        if (distance < nearest) {
            nearest = distance;
            towardsNearest = direction;
        }
        inverseDistanceSum += 1.0 / distance;
    }
    illuminance = qualitySum == 0.0 ? sum : sum / qualitySum;
    const double quality = shot > 0 ? qualitySum / double(shot) : 0.0;
    // The sample reaches as far as the harmonic mean of the distances its rays went, within limits.
    double meanDistance = inverseDistanceSum > 0.0 ? double(shot) / inverseDistanceSum : maximumDistance;
    if (shot > 0 && nearest > maximumDistance * kNearestDistanceFloor) {
        meanDistance = std::clamp(meanDistance, minimumDistance, std::max(minimumDistance, maximumDistance));
        RadiositySample sample;
        sample.point = point;
        sample.normal = shotAboutRaw * 2 > shot ? rawNormal : normal;
        sample.toNearest = towardsNearest;
        sample.illuminance = illuminance;
        sample.harmonicMeanDistance = meanDistance;
        sample.nearestDistance = nearest;
        sample.quality = quality;
        sample.bounce = bounce;
        sample.final = final_;
        const double reach = meanDistance * settings_.errorBound * settings.errorBoundFactor / settings.octreeOverfill;
        state.blockCache.add(sample, reach);
    }
    state.quality = std::max(savedQuality, quality);
    return quality;
}

}  // namespace povtrace
