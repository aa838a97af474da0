// interior { dispersion }: the spectral bands, their indices and hues, worked out by hand from
// POV-Ray 3.7's 380-730 nm spectrum and its hue table.

#include "render/dispersion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

TEST(Dispersion, BandsSplitTheSpectrumEvenly) {
    // 350 nm in 7 bands of 50: the first centred on 405, the middle one on 555.
    EXPECT_FLOAT_EQ(SpectralBand::of(0, 7).wavelength, 405.0f);
    EXPECT_FLOAT_EQ(SpectralBand::of(0, 7).bandwidth, 50.0f);
    EXPECT_FLOAT_EQ(SpectralBand::of(3, 7).wavelength, 555.0f);
    EXPECT_FLOAT_EQ(SpectralBand::of(6, 7).wavelength, 705.0f);
    EXPECT_TRUE(SpectralBand::of(0, 2).monochromatic());
    EXPECT_FALSE(SpectralBand{}.monochromatic());
}

TEST(Dispersion, VioletBendsMoreThanRed) {
    // 405 nm lies 150/350 = 3/7 of the spectrum below the centre: 1.5 * 1.1^(3/7) = 1.56254...
    EXPECT_NEAR(SpectralBand::of(0, 7).ior(1.5, 1.1), 1.5 * std::pow(1.1, 3.0 / 7.0), 1e-12);
    EXPECT_NEAR(SpectralBand::of(0, 7).ior(1.5, 1.1), 1.562539, 1e-6);
    EXPECT_NEAR(SpectralBand::of(3, 7).ior(1.5, 1.1), 1.5, 1e-12);
    EXPECT_NEAR(SpectralBand::of(6, 7).ior(1.5, 1.1), 1.5 / std::pow(1.1, 3.0 / 7.0), 1e-12);
}

TEST(Dispersion, HueTableInterpolatesAndHoldsItsEnds) {
    // Halfway between the 575 and 580 nm rows (0.0429, 0.4297, 1) and (0.0502, 0.4707, 1).
    const glm::dvec3 mid = spectralHueIntegral(577.5);
    EXPECT_NEAR(mid.r, 0.04655, 1e-12);
    EXPECT_NEAR(mid.g, 0.4502, 1e-12);
    EXPECT_NEAR(mid.b, 1.0, 1e-12);
    EXPECT_EQ(spectralHueIntegral(100.0), glm::dvec3(0.0));
    EXPECT_EQ(spectralHueIntegral(900.0), glm::dvec3(1.0));
}

TEST(Dispersion, OneBandIsTheWholeSpectrum) {
    // From 380 to 730 nm: (0.9947 - 0.0009, 1 - 0, 1 - 0.0038).
    const glm::dvec3 hue = SpectralBand::of(0, 1).hue();
    EXPECT_NEAR(hue.r, 0.9938, 1e-9);
    EXPECT_NEAR(hue.g, 1.0, 1e-9);
    EXPECT_NEAR(hue.b, 0.9962, 1e-9);
}

TEST(Dispersion, BandsAddUpToTheWholeSpectrum) {
    // Each band's hue is its slice of the integral times the number of bands, so their mean is the
    // one-band hue; the violet band is blue, the red one red.
    glm::dvec3 mean(0.0);
    for (int band = 0; band < 7; ++band) mean += SpectralBand::of(band, 7).hue() / 7.0;
    EXPECT_NEAR(mean.r, 0.9938, 1e-6);
    EXPECT_NEAR(mean.b, 0.9962, 1e-6);
    const glm::dvec3 violet = SpectralBand::of(0, 7).hue();
    EXPECT_GT(violet.b, violet.r);
    EXPECT_EQ(violet.g, 0.0);
    const glm::dvec3 red = SpectralBand::of(6, 7).hue();
    EXPECT_GT(red.r, red.g);
    EXPECT_EQ(red.b, 0.0);
}

}  // namespace
}  // namespace povtrace
