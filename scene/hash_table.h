#pragma once
// POV-Ray's 4096-entry permutation table, the source of its deterministic "randomness": noise
// patterns and anti-aliasing jitter both index it. It must be POV-Ray's exact table, shuffled by
// POV-Ray's linear congruential generator from seed 0, or jittered samples and noise land elsewhere.

#include <array>
#include <cstdint>
#include <utility>

namespace povtrace {

namespace detail {

constexpr std::array<std::uint16_t, 8192> buildPovrayHashTable() {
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

// Built by the compiler: noise reads the table several times per sample, and a table made on first
// use costs a guard check at every read, as much as the read itself.
inline constexpr std::array<std::uint16_t, 8192> kPovrayHashTable = buildPovrayHashTable();

}  // namespace detail

// 8192 entries: the permutation, then the same permutation again, so that hash sums need no wrap.
constexpr const std::array<std::uint16_t, 8192>& povrayHashTable() { return detail::kPovrayHashTable; }

}  // namespace povtrace
