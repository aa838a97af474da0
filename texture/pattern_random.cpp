#include "texture/pattern_random.h"

#include "scene/hash_table.h"

#include <random>
#include <vector>

namespace povtrace {

namespace {

constexpr std::size_t kTableSize = 32768;

// Boost's uniform_real over a 32-bit engine, as POV-Ray builds the table: the engine's value over 2^32.
std::vector<double> buildTable() {
    std::mt19937 engine;  // default seed 5489, as Boost's
    std::vector<double> table(kTableSize);
    for (double& value : table) value = double(engine() - std::mt19937::min()) / 4294967296.0;
    return table;
}

}  // namespace

double patternRandom(std::size_t index) {
    static const std::vector<double> table = buildTable();
    return table[index % kTableSize];
}

int hashCell(int x, int y, int z) {
    const auto& hash = povrayHashTable();
    return hash[std::size_t(hash[std::size_t(hash[std::size_t(x & 0xfff)] ^ (y & 0xfff))] ^ (z & 0xfff))];
}

}  // namespace povtrace
