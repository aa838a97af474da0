#include "lexer/decimal_fast_path.h"

#include <cstdint>

namespace povtrace {

namespace {

constexpr std::uint64_t kMaxExactInteger = std::uint64_t(1) << 53;
// 10^0 .. 10^22: every one of them is a double exactly (5^22 < 2^53).
constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr int kMaxPower = 22;

}  // namespace

std::optional<double> exactDecimalValue(std::string_view spelling) {
    const char* at = spelling.data();
    const char* const end = at + spelling.size();
    // Past 2^53 the digits have no exact double; stopping there also keeps the 64-bit sum from overflowing.
    std::uint64_t digits = 0;
    auto readDigits = [&] {
        for (; at != end; ++at) {
            const unsigned digit = unsigned(*at) - unsigned('0');
            if (digit > 9) break;
            digits = digits * 10 + digit;
            if (digits > kMaxExactInteger) return false;
        }
        return true;
    };
    const char* const first = at;
    if (!readDigits()) return std::nullopt;
    int power = 0;  // the decimal exponent that applies to `digits`
    if (at != end && *at == '.') {
        const char* const fraction = ++at;
        if (!readDigits()) return std::nullopt;
        power = -int(at - fraction);
        if (at - first == 1) return std::nullopt;  // "." alone
    }
    if (at == first) return std::nullopt;
    if (at != end && (*at == 'e' || *at == 'E')) {
        ++at;
        bool negative = false;
        if (at != end && (*at == '+' || *at == '-')) negative = *at++ == '-';
        if (at == end) return std::nullopt;
        int exponent = 0;
        for (; at != end; ++at) {
            const unsigned digit = unsigned(*at) - unsigned('0');
            if (digit > 9) break;
            exponent = exponent * 10 + int(digit);
            if (exponent > 1000) return std::nullopt;
        }
        power += negative ? -exponent : exponent;
    }
    if (at != end || power < -kMaxPower || power > kMaxPower) return std::nullopt;
    const double significand = double(digits);
    return power < 0 ? significand / kPowersOfTen[-power] : significand * kPowersOfTen[power];
}

}  // namespace povtrace
