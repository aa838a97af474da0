#pragma once
// The sources of the ripples and waves patterns, as POV-Ray 3.7 places them: global_settings
// { number_of_waves } of them (10 unless the scene says), source i on the unit sphere in the direction
// of the vector noise at (i,0,0), each with its own frequency for `waves` from POV-Ray's random
// generator. Source i does not depend on how many there are.

#include "texture/lookup_settings.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

inline constexpr int kDefaultWaveCount = 10;

struct WaveSources {
    std::vector<glm::dvec3> position;
    std::vector<double> frequency;  // in (0.01, 1.01)
    int count() const { return int(position.size()); }
};

WaveSources makeWaveSources(int count);

// The default ten, built once.
const WaveSources& defaultWaveSources();

inline const WaveSources& waveSourcesOf(const LookupSettings& settings) {
    return settings.waves ? *settings.waves : defaultWaveSources();
}

}  // namespace povtrace
