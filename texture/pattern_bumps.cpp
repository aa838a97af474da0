#include "texture/pattern_bumps.h"

#include "texture/pattern_functions.h"
#include "texture/waveforms.h"

#include <cmath>

namespace povtrace {

namespace {

// The sum over the sources of each one's push: along the unit direction from the source, by
// height(i, distance), averaged over the sources. At a source itself the distance counts as 1.
template <typename Height>
glm::dvec3 radialPush(const glm::dvec3& p, const WaveSources& sources, Height height) {
    glm::dvec3 sum(0.0);
    const double count = double(sources.count());
    for (int i = 0; i < sources.count(); ++i) {
        const glm::dvec3 away = p - sources.position[std::size_t(i)];
        double distance = std::sqrt(away.x * away.x + away.y * away.y + away.z * away.z);
        if (distance == 0.0) distance = 1.0;
        sum += (height(i, distance) / (distance * count)) * away;
    }
    return sum;
}

}  // namespace

glm::dvec3 ripplesBump(const Pattern& pattern, double amount, const glm::dvec3& p, const WaveSources& sources) {
    return radialPush(p, sources, [&](int, double distance) {
        return cycloidal(distance * pattern.frequency + pattern.phase) * amount;
    });
}

// Each wave's height is divided by its frequency: the long waves push hardest.
glm::dvec3 wavesBump(const Pattern& pattern, double amount, const glm::dvec3& p, const WaveSources& sources) {
    return radialPush(p, sources, [&](int i, double distance) {
        const double frequency = sources.frequency[std::size_t(i)];
        return cycloidal(distance * pattern.frequency * frequency + pattern.phase) * amount / frequency;
    });
}

glm::dvec3 quiltedBump(const Pattern& pattern, double amount, const glm::dvec3& p) {
    const glm::dvec3 offset{p.x - povFloor(p.x) - 0.5, p.y - povFloor(p.y) - 0.5, p.z - povFloor(p.z) - 0.5};
    const double length = std::sqrt(offset.x * offset.x + offset.y * offset.y + offset.z * offset.z);
    return amount * (quiltCubic(length, pattern.parameters->control0, pattern.parameters->control1) * offset);
}

}  // namespace povtrace
