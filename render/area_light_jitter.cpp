#include "render/area_light_jitter.h"

#include <bit>
#include <cstdint>

namespace povtrace {

namespace {

// SplitMix64's finaliser: every input bit reaches every output bit, so points a rounding error apart
// still get unrelated offsets.
std::uint64_t mix(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    x ^= x >> 31;
    return x;
}

std::uint64_t combine(std::uint64_t seed, std::uint64_t value) {
    return mix(seed ^ (value + 0x9e3779b97f4a7c15ull));
}

std::uint64_t bitsOf(double value) {
    return std::bit_cast<std::uint64_t>(value + 0.0);  // -0 and +0 are the same point
}

// The top 53 bits as a double in [0, 1).
double unitInterval(std::uint64_t bits) {
    return double(bits >> 11) * 0x1.0p-53;
}

}  // namespace

glm::dvec2 areaLightJitter(const glm::dvec3& point, std::size_t light, int u, int v) {
    std::uint64_t seed = combine(0, bitsOf(point.x));
    seed = combine(seed, bitsOf(point.y));
    seed = combine(seed, bitsOf(point.z));
    seed = combine(seed, light);
    seed = combine(seed, (std::uint64_t(std::uint32_t(u)) << 32) | std::uint32_t(v));
    return {unitInterval(seed) - 0.5, unitInterval(mix(seed + 0x9e3779b97f4a7c15ull)) - 0.5};
}

}  // namespace povtrace
