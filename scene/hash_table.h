#pragma once
// POV-Ray's 4096-entry permutation table, the source of its deterministic "randomness": noise
// patterns and anti-aliasing jitter both index it. It must be POV-Ray's exact table, shuffled by
// POV-Ray's linear congruential generator from seed 0, or jittered samples and noise land elsewhere.

#include <array>
#include <cstdint>

namespace povtrace {

// 8192 entries: the permutation, then the same permutation again, so that hash sums need no wrap.
const std::array<std::uint16_t, 8192>& povrayHashTable();

}  // namespace povtrace
