#pragma once
// The value of a short decimal spelling in one exact floating-point operation (Clinger's fast path).
// When the digits, read as an integer, fit in a double's 53-bit significand and the power of ten is
// at most 10^22 (itself exact), one multiplication or division by that power is correctly rounded,
// so the result is the very double a full decimal conversion (std::from_chars) gives. Scene files
// are full of numbers like 1.3297 and -0.4467; they all take this path.

#include <optional>
#include <string_view>

namespace povtrace {

// The value of `spelling` (digits, an optional '.' and digits, an optional exponent, as the lexer
// accepts them), or nullopt when the fast path cannot promise the correctly rounded value.
std::optional<double> exactDecimalValue(std::string_view spelling);

}  // namespace povtrace
