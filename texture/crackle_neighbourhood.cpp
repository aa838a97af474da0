#include "texture/crackle_neighbourhood.h"

#include "texture/pattern_random.h"

#include <cstdlib>

namespace povtrace {

namespace {

std::array<glm::ivec3, kCrackleNeighbours> buildOffsets() {
    std::array<glm::ivec3, kCrackleNeighbours> offsets{};
    std::size_t n = 0;
    for (int x = -2; x <= 2; ++x)
        for (int y = -2; y <= 2; ++y)
            for (int z = -2; z <= 2; ++z)
                if ((std::abs(x) == 2) + (std::abs(y) == 2) + (std::abs(z) == 2) <= 1) offsets[n++] = {x, y, z};
    return offsets;
}

struct Neighbourhood {
    bool filled = false;
    glm::ivec3 cube{0};
    std::array<glm::dvec3, kCrackleNeighbours> points;
};

}  // namespace

const std::array<glm::ivec3, kCrackleNeighbours>& crackleNeighbourOffsets() {
    static const std::array<glm::ivec3, kCrackleNeighbours> offsets = buildOffsets();
    return offsets;
}

glm::dvec3 cellPoint(const glm::ivec3& cell) {
    const std::size_t seed = std::size_t(hashCell(cell.x & 0xfff, cell.y & 0xfff, cell.z & 0xfff));
    return {cell.x + patternRandom(seed), cell.y + patternRandom(seed + 1), cell.z + patternRandom(seed + 2)};
}

const std::array<glm::dvec3, kCrackleNeighbours>& crackleNeighbourhood(const glm::ivec3& cube) {
    thread_local Neighbourhood last;
    if (!last.filled || last.cube != cube) {
        const auto& offsets = crackleNeighbourOffsets();
        for (std::size_t i = 0; i < kCrackleNeighbours; ++i) last.points[i] = cellPoint(cube + offsets[i]);
        last.cube = cube;
        last.filled = true;
    }
    return last.points;
}

}  // namespace povtrace
