// Ripples and waves: concentric sine waves spreading from fixed sources (texture/wave_sources.h), as
// POV-Ray 3.7 computes them for pigments. Both read the pattern's frequency and phase themselves,
// and the pattern's shaping applies them again afterwards, as in POV-Ray.

#include "texture/pattern_functions.h"
#include "texture/wave_sources.h"
#include "texture/waveforms.h"

#include <cmath>

namespace povtrace {

namespace {

const WaveSources& sourcesFor(const PatternLookup& lookup) {
    return lookup.settings ? waveSourcesOf(*lookup.settings) : defaultWaveSources();
}

double length(const glm::dvec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// The distance from a source, 1 at the source itself.
double distanceFrom(const glm::dvec3& p, const glm::dvec3& source) {
    const double d = length(p - source);
    return d == 0.0 ? 1.0 : d;
}

}  // namespace

double ripplesPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    const WaveSources& sources = sourcesFor(lookup);
    double sum = 0.0;
    for (const glm::dvec3& source : sources.position)
        sum += cycloidal(distanceFrom(p, source) * pattern.frequency + pattern.phase);
    return 0.5 * (1.0 + sum / double(sources.count()));
}

double wavesPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    const WaveSources& sources = sourcesFor(lookup);
    double sum = 0.0;
    for (int i = 0; i < sources.count(); ++i) {
        const double frequency = sources.frequency[std::size_t(i)];
        const double d = distanceFrom(p, sources.position[std::size_t(i)]);
        sum += cycloidal(d * pattern.frequency * frequency + pattern.phase) / frequency;
    }
    return 0.2 * (2.5 + sum / double(sources.count()));
}

}  // namespace povtrace
