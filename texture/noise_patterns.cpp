// Patterns built on solid noise and turbulence: bozo, spotted and bumps (noise itself), dents, granite,
// wrinkles, agate, marble, wood and the spirals, as POV-Ray 3.7 computes them. Marble, wood, agate and
// the spirals read the pattern's classic turbulence themselves (POV-Ray's Search_For_Turb).

#include "scene/noise.h"
#include "texture/pattern_functions.h"
#include "texture/waveforms.h"

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

TurbulenceParameters parametersOf(const Turbulence& t) { return {t.octaves, t.lambda, t.omega}; }

// The classic turbulence's scalar sum along x, or 0 without one: what marble and the spirals add.
double turbulenceOffset(const Pattern& pattern, const glm::dvec3& p, int generator) {
    const std::optional<Turbulence>& t = pattern.warps->turbulence;
    if (!t) return 0.0;
    return t->amount.x * turbulence(p, parametersOf(*t), generator);
}

// Generators 2 and 3 stretch noise to make the most of [0, 1]; generator 1 keeps it as it is.
double stretchedNoise(const glm::dvec3& p, int generator) {
    const double n = noise(p, generator);
    return generator > 1 ? std::min(std::max(n * 2.0 - 0.5, 0.0), 1.0) : n;
}

// The angle of (x, y) about z, 0 to 2 pi, as the spirals measure it.
double spiralAngle(double x, double y, double radius) {
    if (radius == 0.0) return 0.0;
    return x < 0.0 ? 3.0 * M_PI_2 - std::asin(y / radius) : M_PI_2 + std::asin(y / radius);
}

}  // namespace

double noisePattern(const Pattern&, const glm::dvec3& p, const PatternLookup& lookup) {
    return noise(p, lookup.noiseGenerator);
}

double dentsPattern(const Pattern&, const glm::dvec3& p, const PatternLookup& lookup) {
    const double n = noise(p, lookup.noiseGenerator);
    return n * n * n;
}

// Six octaves of noise folded about its middle, at four times the scale.
double granitePattern(const Pattern&, const glm::dvec3& p, const PatternLookup& lookup) {
    const glm::dvec3 scaled = p * 4.0;
    double sum = 0.0, frequency = 1.0;
    for (int i = 0; i < 6; frequency *= 2.0, ++i) {
        const double n = noise(scaled * frequency, lookup.noiseGenerator);
        const double folded = lookup.noiseGenerator == 1 ? std::fabs(0.5 - n) : std::min(std::fabs(1.0 - 2.0 * n), 0.5);
        sum += folded / frequency;
    }
    return sum;
}

// Ten octaves of noise, each at twice the frequency and half the weight of the one before.
double wrinklesPattern(const Pattern&, const glm::dvec3& p, const PatternLookup& lookup) {
    double value = stretchedNoise(p, lookup.noiseGenerator);
    double lambda = 2.0, omega = 0.5;
    for (int i = 1; i < 10; ++i) {
        value += omega * stretchedNoise(p * lambda, lookup.noiseGenerator);
        lambda *= 2.0;
        omega *= 0.5;
    }
    return value / 2.0;
}

double agatePattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    // The parser gives every agate a classic turbulence, for its octaves, omega and lambda.
    const Turbulence t = pattern.warps->turbulence.value_or(Turbulence{});
    const double turb = pattern.parameters->agateTurbulence * turbulence(p, parametersOf(t), lookup.noiseGenerator);
    const double value = 0.5 * (cycloidal(1.3 * turb + 1.1 * p.z) + 1.0);
    if (value < 0.0) return 0.0;
    return std::pow(std::min(1.0, value), 0.77);
}

double marblePattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    return p.x + turbulenceOffset(pattern, p, lookup.noiseGenerator);
}

// Rings about the z axis; turbulence makes them wave, through the vector noise.
double woodPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    double x = 0.0, y = 0.0;
    if (const std::optional<Turbulence>& t = pattern.warps->turbulence) {
        const glm::dvec3 d = dturbulence(p, parametersOf(*t));
        x = cycloidal((p.x + d.x) * t->amount.x);
        y = cycloidal((p.y + d.y) * t->amount.y);
    }
    x += p.x;
    y += p.y;
    return std::sqrt(x * x + y * y + 0.0 * 0.0);
}

double spiral1Pattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    const double turb = turbulenceOffset(pattern, p, lookup.noiseGenerator);
    const double radius = std::sqrt(p.x * p.x + p.y * p.y);
    const double angle = spiralAngle(p.x, p.y, radius);
    return p.z + radius + double(pattern.parameters->arms) * angle / kTwoPi + turb;
}

double spiral2Pattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    const double turb = turbulenceOffset(pattern, p, lookup.noiseGenerator);
    const double radius = std::sqrt(p.x * p.x + p.y * p.y);
    const double angle = spiralAngle(p.x, p.y, radius);
    return triangleWave(radius) + triangleWave(p.z + radius + double(pattern.parameters->arms) * angle / kTwoPi + turb);
}

}  // namespace povtrace
