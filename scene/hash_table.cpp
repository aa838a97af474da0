#include "scene/hash_table.h"

// The table is built by the compiler now (hash_table.h); these entries, as the generator run by hand
// at start-up gave them, check that it builds the same one.
static_assert(povtrace::povrayHashTable()[0] == 2291 && povtrace::povrayHashTable()[1] == 2574 &&
              povtrace::povrayHashTable()[2] == 3654 && povtrace::povrayHashTable()[4095] == 3088 &&
              povtrace::povrayHashTable()[4096] == 2291);
