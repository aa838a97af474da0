#include "lexer/decimal_fast_path.h"

#include <cstdint>

namespace povtrace {

namespace {

constexpr std::uint64_t kMaxExactInteger = std::uint64_t(1) << 53;
// 10^0 .. 10^22: every one of them is a double exactly (5^22 < 2^53).
constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr int kMaxPower = 22;
// More digits than this might overflow the 64-bit accumulator before the 2^53 test sees them.
constexpr int kMaxDigits = 19;

bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::optional<double> exactDecimalValue(std::string_view spelling) {
    std::size_t at = 0;
    std::uint64_t digits = 0;
    int digitCount = 0;
    int power = 0;  // the decimal exponent that applies to `digits`
    bool anyDigit = false;
    auto readDigits = [&](bool fraction) {
        for (; at < spelling.size() && isDigit(spelling[at]); ++at) {
            anyDigit = true;
            // Leading zeros add nothing to the value, and are not counted against the digit limit.
            if (digits != 0 || spelling[at] != '0') ++digitCount;
            digits = digits * 10 + std::uint64_t(spelling[at] - '0');
            if (fraction) --power;
            if (digitCount > kMaxDigits) return false;
        }
        return true;
    };
    if (!readDigits(false)) return std::nullopt;
    if (at < spelling.size() && spelling[at] == '.') {
        ++at;
        if (!readDigits(true)) return std::nullopt;
    }
    if (!anyDigit) return std::nullopt;
    if (at < spelling.size() && (spelling[at] == 'e' || spelling[at] == 'E')) {
        ++at;
        bool negative = false;
        if (at < spelling.size() && (spelling[at] == '+' || spelling[at] == '-')) negative = spelling[at++] == '-';
        if (at == spelling.size()) return std::nullopt;
        int exponent = 0;
        for (; at < spelling.size() && isDigit(spelling[at]); ++at) {
            exponent = exponent * 10 + (spelling[at] - '0');
            if (exponent > 1000) return std::nullopt;
        }
        power += negative ? -exponent : exponent;
    }
    if (at != spelling.size() || digits > kMaxExactInteger) return std::nullopt;
    if (power < -kMaxPower || power > kMaxPower) return std::nullopt;
    const double significand = double(digits);
    return power < 0 ? significand / kPowersOfTen[-power] : significand * kPowersOfTen[power];
}

}  // namespace povtrace
