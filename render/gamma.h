#pragma once
// Gamma as POV-Ray 3.7 handles it. Colours in a scene are in the "working" space that assumed_gamma
// names; with gamma handling on, the picture is linear light, encoded for the file (sRGB for PNG by
// default). Scenes that predate 3.7 and never set assumed_gamma get no gamma handling at all: their
// colour values go to the file as they are (PyMOL's files land here).

#include "image/image_io.h"
#include "scene/scene.h"

#include <optional>
#include <string>

namespace povtrace {

struct GammaPolicy {
    bool enabled = true;
    double workingGamma = 1.0;  // scene value v means linear light v^workingGamma
    // A scene before 3.7 that sets assumed_gamma (POV-Ray's "AssumedGamma36" mode) takes an image
    // that names no gamma of its own as already in the working gamma: its values are used as they are.
    bool imagesInWorkingGamma = false;
};

GammaPolicy gammaPolicy(const Scene& scene);

// How linear pictures are encoded into a file. `fileGamma` is POV-Ray's File_Gamma ("sRGB" or a
// number); unset means sRGB, POV-Ray 3.7's default.
Encoding fileEncoding(const GammaPolicy& policy, const std::optional<std::string>& fileGamma);

}  // namespace povtrace
