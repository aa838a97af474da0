#pragma once
// What looking a texture up needs to know of the scene beyond the texture itself.

namespace povtrace {

struct WaveSources;

struct LookupSettings {
    // The scene's gamma handling (render/gamma.h): with it on, an image's values are decoded to linear
    // light and re-encoded for the working gamma; with it off they are used as the file has them.
    bool gammaHandling = true;
    double workingGamma = 1.0;
    // Images that name no gamma are taken as in the working gamma already (render/gamma.h).
    bool imagesInWorkingGamma = false;
    // global_settings { noise_generator }, or the default of the scene's language version (1 before
    // 3.5, else 2): the noise of patterns that do not name their own.
    int noiseGenerator = 2;
    // global_settings { number_of_waves }: the sources of ripples and waves; none: the default ten.
    const WaveSources* waves = nullptr;
};

}  // namespace povtrace
