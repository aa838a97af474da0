#pragma once
// `povtrace compare scene.pov [switches]`: renders the scene with povtrace and with POV-Ray at the same
// switches, prints how far apart the pictures are, and writes ours | POV-Ray's | their difference.

#include <string>
#include <vector>

namespace povtrace {

// Returns the exit status: 0 when the pictures match, 1 when they do not, 2 when either render failed.
int runCompare(const std::vector<std::string>& arguments);

}  // namespace povtrace
