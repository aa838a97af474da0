#pragma once
// The periodic shapes POV-Ray's patterns are built from, with POV-Ray's exact arithmetic: its sine of
// a value's fraction (cycloidal) and its triangle wave.

#include <cmath>

namespace povtrace {

inline constexpr double kTwoPi = 6.283185307179586476925286766559;

// sin(2 pi v), from v's fraction. POV-Ray scales the fraction by 50000 and back before taking the
// sine; the rounding that leaves is kept. Negative values give the sine's odd mirror image.
inline double cycloidal(double v) {
    if (v >= 0.0) return std::sin((v - std::floor(v)) * 50000.0 / 50000.0 * kTwoPi);
    return 0.0 - std::sin((0.0 - (v + std::floor(0.0 - v))) * 50000.0 / 50000.0 * kTwoPi);
}

// 0 at whole numbers, rising to 1 halfway between and back.
inline double triangleWave(double v) {
    const double offset = v >= 0.0 ? v - std::floor(v) : v + 1.0 + std::floor(std::fabs(v));
    return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

// POV-Ray's FLOOR(): floor, except that a negative whole number goes one lower (FLOOR(-1) is -2).
inline double povFloor(double v) { return v >= 0.0 ? std::floor(v) : 0.0 - std::floor(0.0 - v) - 1.0; }

}  // namespace povtrace
