#pragma once
// POV-Ray's animation loop: which frames the options ask for, the clock of each, and the file each
// frame is written to. POV-Ray animates unless Initial_Frame and Final_Frame are both unset (or 0)
// or both 1; a still sees frame_number 0 and the Clock option as its clock.

#include "app/options.h"
#include "parser/parser.h"

#include <filesystem>
#include <vector>

namespace povtrace {

struct AnimationPlan {
    bool animated = false;
    std::vector<AnimationFrame> frames;  // in render order; one for a still
    int frameNumberDigits = 1;           // frame numbers in file names are padded to this width
};

AnimationPlan planAnimation(const Options& options);

// scene.png for a still; scene07.png for frame 7 of 10..99 frames, as POV-Ray names them.
std::filesystem::path frameOutputPath(const std::filesystem::path& stillPath, const AnimationPlan& plan,
                                      const AnimationFrame& frame);

}  // namespace povtrace
