#pragma once
// POV-Ray 3.7's radiosity: the light a diffuse surface gets from everything around it, gathered by
// shooting rays over the hemisphere at a few points and reused (render/radiosity_cache.h) at the
// points between them. A pretrace at coarse pixel spacings fills the cache first, at a tighter error
// bound (low_error_factor); the final render reuses it and gathers where it finds nothing.
//
// The picture must not depend on the number of threads, so each block of the picture keeps what it
// gathers in a cache of its own, which it reads besides the shared one: in the pretrace the blocks'
// caches join the shared cache in block order after each pass; in the final render they are dropped
// when the block is done.

#include "geometry/ray.h"
#include "render/radiosity_cache.h"
#include "render/radiosity_directions.h"
#include "scene/radiosity.h"

#include <glm/vec3.hpp>

#include <functional>
#include <vector>

namespace povtrace {

// The settings in force at one bounce depth (POV-Ray's RadiosityRecursionSettings).
struct RadiosityBounce {
    int raysPerSample = 0;
    int reuseCount = 0;              // the reuse weight a point needs before it need not gather
    double errorBoundFactor = 1.0;
    double minReuseFactor = 0.0;     // of the distance to the camera
    double maxReuseFactor = 0.0;
    double octreeOverfill = 1.0;     // samples filed this much smaller than their reach
    int traceLevel = 0;              // the trace level the gathering rays start at
    double weight = 0.0;             // their weight, for adc_bailout
};
std::vector<RadiosityBounce> radiosityBounces(const RadiositySettings& settings);

// One ray the gathering shoots, and what it brought back.
struct GatherRay {
    Ray ray;
    int bounce = 0;          // the radiosity depth of the surfaces it meets
    int traceLevel = 0;
    int maxTraceLevel = 0;
    double weight = 0.0;
    double adcBailout = 0.0;
};
struct Gathered {
    glm::dvec3 color{0.0};
    double distance = 0.0;   // infinite where it met nothing
};
using TraceGatherRay = std::function<Gathered(const GatherRay&)>;

class Radiosity {
public:
    Radiosity(const RadiositySettings& settings, const glm::dvec3& camera, int maxTraceLevel);

    const RadiositySettings& settings() const { return settings_; }
    // Whether a surface met at this radiosity depth gathers (recursion_limit).
    bool gathers(int bounce) const { return bounce < int(bounces_.size()); }

    // The light arriving at `point` (times brightness, after gray_threshold): reused or gathered.
    // `weight`: how much the result can count in the pixel, which loosens the error bound below 0.25.
    glm::dvec3 ambient(const glm::dvec3& point, const glm::dvec3& rawNormal, const glm::dvec3& layerNormal,
                       double weight, int bounce, const TraceGatherRay& trace) const;

    // The pretrace (at low_error_factor) or the final render.
    void beginPretrace() { final_ = false; }
    void beginFinal() { final_ = true; }
    bool pretracing() const { return !final_; }
    // On the thread that renders a block, before it starts: an empty cache of its own.
    void beginBlock() const;
    // After a pretrace block, on its thread: the samples it gathered, for endPass.
    RadiosityCache takeBlockSamples() const;
    // After a pretrace pass: the blocks' samples, in block order, join the shared cache.
    void endPass(const std::vector<RadiosityCache>& blocks);

    std::size_t sampleCount() const { return shared_.size(); }

private:
    // Shoots the rays and files the sample; returns its quality (how far its rays could trust what
    // they reused) and sets `illuminance`.
    double gather(const glm::dvec3& point, const glm::dvec3& rawNormal, const glm::dvec3& normal, int bounce,
                  const TraceGatherRay& trace, glm::dvec3& illuminance) const;

    RadiositySettings settings_;
    glm::dvec3 camera_;
    int maxTraceLevel_;
    std::vector<RadiosityBounce> bounces_;
    RadiosityDirections directions_;
    bool final_ = false;
    mutable RadiosityCache shared_;
};

}  // namespace povtrace
