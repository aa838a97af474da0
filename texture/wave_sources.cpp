#include "texture/wave_sources.h"

#include "scene/noise.h"

#include <cmath>
#include <cstdint>

namespace povtrace {

WaveSources makeWaveSources(int count) {
    WaveSources sources;
    sources.position.reserve(std::size_t(count));
    sources.frequency.reserve(std::size_t(count));
    // POV-Ray's linear congruential generator from its fixed seed, in 32-bit arithmetic.
    std::uint32_t state = std::uint32_t(-560851967);
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 d = dnoise(glm::dvec3(double(i), 0.0, 0.0));
        sources.position.push_back(d / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
        state = state * 1812433253u + 12345u;
        const int bits = int(std::int32_t(state) >> 16) & 0x7FFF;
        sources.frequency.push_back(double(bits) * 0.000030518509476 + 0.01);
    }
    return sources;
}

const WaveSources& defaultWaveSources() {
    static const WaveSources sources = makeWaveSources(kDefaultWaveCount);
    return sources;
}

}  // namespace povtrace
