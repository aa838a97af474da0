#include "scene/hash_table.h"

namespace povtrace {

namespace {

std::array<std::uint16_t, 8192> buildHashTable() {
    std::array<std::uint16_t, 8192> table{};
    for (int i = 0; i < 4096; ++i) table[i] = std::uint16_t(i);
    // POV-Ray's generator: a 32-bit state advanced as state * 1812433253 + 12345, bits 16..30 used.
    std::uint32_t state = 0;
    for (int i = 4095; i >= 0; --i) {
        state = state * 1812433253u + 12345u;
        const int j = int((state >> 16) & 0x7fff) % 4096;
        std::swap(table[i], table[j]);
    }
    for (int i = 0; i < 4096; ++i) table[4096 + i] = table[i];
    return table;
}

}  // namespace

const std::array<std::uint16_t, 8192>& povrayHashTable() {
    static const std::array<std::uint16_t, 8192> table = buildHashTable();
    return table;
}

}  // namespace povtrace
