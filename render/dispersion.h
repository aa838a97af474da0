#pragma once
// interior { dispersion F dispersion_samples N }: light split into N bands of wavelength between
// 380 and 730 nm, each refracted with its own index and seen in its own hue, as POV-Ray 3.7 does.

#include <glm/vec3.hpp>

namespace povtrace {

// One band of the visible spectrum, in nanometres: the k-th of n equal bands has its centre at
// 380 + 350 (k + 1/2) / n and is 350 / n wide. A ray that carries one is monochromatic: every
// refraction after it bends by that band's index only.
struct SpectralBand {
    float wavelength = 0.0f;  // 0: white light, not split yet
    float bandwidth = 0.0f;

    static SpectralBand of(int band, int bands);
    bool monochromatic() const { return wavelength > 0.0f; }

    // The index this band sees where `ior` is the ratio for the centre of the spectrum and
    // `dispersion` the ratio of violet's index to red's: ior * dispersion^-((wavelength - 555) / 350).
    double ior(double ior, double dispersion) const;
    // The colour of the band, scaled so that the n bands of a spectrum add up to n times white
    // (nearly): white seen through a clear dispersing object stays white.
    glm::dvec3 hue() const;
};

// The integral of the spectrum's colour from its violet end up to `wavelength` (a table of
// POV-Ray's, in 5 nm steps from 375 to 740 nm, interpolated linearly and held at its ends).
glm::dvec3 spectralHueIntegral(double wavelength);

}  // namespace povtrace
