// Ripples and waves: concentric sine waves spreading from ten fixed sources, as POV-Ray 3.7 computes
// them for pigments. The sources lie on the unit sphere, in the directions of the vector noise at
// (0,0,0) to (9,0,0); each wave of `waves` has its own frequency from POV-Ray's random generator.
// Both read the pattern's frequency and phase themselves, and the pattern's shaping applies them
// again afterwards, as in POV-Ray.

#include "scene/noise.h"
#include "texture/pattern_functions.h"
#include "texture/waveforms.h"

#include <array>
#include <cmath>
#include <cstdint>

namespace povtrace {

namespace {

constexpr int kWaveCount = 10;

struct WaveSources {
    std::array<glm::dvec3, kWaveCount> position;
    std::array<double, kWaveCount> frequency;
};

double length(const glm::dvec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

WaveSources buildSources() {
    WaveSources sources;
    // POV-Ray's linear congruential generator from its fixed seed, in 32-bit arithmetic.
    std::uint32_t state = std::uint32_t(-560851967);
    for (int i = 0; i < kWaveCount; ++i) {
        const glm::dvec3 direction = dnoise(glm::dvec3(double(i), 0.0, 0.0));
        sources.position[std::size_t(i)] = direction / length(direction);
        state = state * 1812433253u + 12345u;
        const int bits = int(std::int32_t(state) >> 16) & 0x7FFF;
        sources.frequency[std::size_t(i)] = double(bits) * 0.000030518509476 + 0.01;
    }
    return sources;
}

const WaveSources& waveSources() {
    static const WaveSources sources = buildSources();
    return sources;
}

// The distance from a source, 1 at the source itself.
double distanceFrom(const glm::dvec3& p, const glm::dvec3& source) {
    const double d = length(p - source);
    return d == 0.0 ? 1.0 : d;
}

}  // namespace

double ripplesPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    const WaveSources& sources = waveSources();
    double sum = 0.0;
    for (int i = 0; i < kWaveCount; ++i)
        sum += cycloidal(distanceFrom(p, sources.position[std::size_t(i)]) * pattern.frequency + pattern.phase);
    return 0.5 * (1.0 + sum / double(kWaveCount));
}

double wavesPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    const WaveSources& sources = waveSources();
    double sum = 0.0;
    for (int i = 0; i < kWaveCount; ++i) {
        const double frequency = sources.frequency[std::size_t(i)];
        const double d = distanceFrom(p, sources.position[std::size_t(i)]);
        sum += cycloidal(d * pattern.frequency * frequency + pattern.phase) / frequency;
    }
    return 0.2 * (2.5 + sum / double(kWaveCount));
}

}  // namespace povtrace
