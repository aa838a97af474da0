#pragma once
// The fixed random numbers POV-Ray 3.7 gives cells, crackle and black holes: a table of 32768 values in
// [0, 1) from the Mersenne twister with its default seed, indexed through the noise hash table. The
// same table serves patterns and warps (POV-Ray keeps two copies of it).

#include <cstddef>

namespace povtrace {

// Entry `index` (modulo the table's size).
double patternRandom(std::size_t index);

// POV-Ray's Hash3d: the noise hash table applied to each coordinate's low 12 bits in turn.
int hashCell(int x, int y, int z);

}  // namespace povtrace
