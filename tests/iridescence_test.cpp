// finish { irid } against values worked out by hand from POV-Ray 3.7's thin-film formula.

#include "render/iridescence.h"

#include <gtest/gtest.h>

#include <cmath>

namespace povtrace {
namespace {

const glm::dvec3 kDominantWavelengths{0.70, 0.52, 0.48};

TEST(Iridescence, HeadOnFilmShiftsEachWavelengthByItsPhase) {
    // Light and eye along the normal: the path is 2 cosines of 1, the phase 2 pi 0.1 2 = 0.4 pi,
    // which is 4/7 pi for 0.70, 10/13 pi for 0.52 and 5/6 pi for 0.48.
    const Iridescence irid{0.5, 0.1, 0.0};
    const glm::dvec3 f = iridFactor(irid, 0.1, kDominantWavelengths, {0, 0, -1}, {0, 0, 1}, {0, 0, -1});
    EXPECT_NEAR(f.r, 1.0 + 0.5 * std::cos(4.0 / 7.0 * M_PI), 1e-12);   // 0.88874
    EXPECT_NEAR(f.g, 1.0 + 0.5 * std::cos(10.0 / 13.0 * M_PI), 1e-12); // 0.62574
    EXPECT_NEAR(f.b, 1.0 - 0.5 * std::sqrt(3.0) / 2.0, 1e-12);         // 0.56699
}

TEST(Iridescence, OnlyTheCosinesSizesCount) {
    // 60 degrees to the light (cos 1/2) and head on to the eye: path 1.5, phase 0.3 pi for 0.1;
    // over 0.48 that is 5/8 pi. Reversing either direction changes nothing.
    const Iridescence irid{0.25, 0.1, 0.0};
    const glm::dvec3 toLight{0, std::sqrt(3.0) / 2.0, -0.5};
    const double expectedBlue = 1.0 + 0.25 * std::cos(5.0 / 8.0 * M_PI);
    EXPECT_NEAR(iridFactor(irid, 0.1, kDominantWavelengths, toLight, {0, 0, 1}, {0, 0, -1}).b, expectedBlue, 1e-12);
    EXPECT_NEAR(iridFactor(irid, 0.1, kDominantWavelengths, -toLight, {0, 0, -1}, {0, 0, -1}).b, expectedBlue, 1e-12);
}

TEST(Iridescence, NoFilmBrightensByTheAmount) {
    const Iridescence irid{0.3, 0.0, 0.0};
    const glm::dvec3 f = iridFactor(irid, 0.0, kDominantWavelengths, {0, 1, 0}, {1, 0, 0}, {0, 1, 0});
    EXPECT_DOUBLE_EQ(f.r, 1.3);
    EXPECT_DOUBLE_EQ(f.g, 1.3);
    EXPECT_DOUBLE_EQ(f.b, 1.3);
}

TEST(Iridescence, TurbulenceVariesTheThicknessWithinItsShare) {
    const Iridescence still{0.5, 2.0, 0.0};
    EXPECT_DOUBLE_EQ(iridFilmThickness(still, {0.3, 0.7, 1.1}, 2), 2.0);
    // Five octaves of noise (about [0, 1]) halving each time sum to at most about 1.9375, so 2 t - 1
    // lies in about [-1, 2.875]: the film between 2 (1 - 0.5) and 2 (1 + 0.5 * 2.875), give or take
    // the noise's small overshoot.
    const Iridescence turbulent{0.5, 2.0, 0.5};
    double lowest = 2.0, highest = 2.0;
    for (int i = 0; i < 200; ++i) {
        const double t = iridFilmThickness(turbulent, {0.37 * i, 0.11 * i, -0.23 * i}, 2);
        EXPECT_GE(t, 0.8);
        EXPECT_LE(t, 5.0);
        lowest = std::min(lowest, t);
        highest = std::max(highest, t);
    }
    EXPECT_GT(highest - lowest, 0.1);  // the film does vary
}

}  // namespace
}  // namespace povtrace
