// Tests for lexer/decimal_fast_path.h: the one-operation conversion must give exactly what a full
// conversion gives, and must decline whatever it cannot promise.

#include "lexer/decimal_fast_path.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace povtrace {
namespace {

double fullConversion(const std::string& spelling) {
    double value = 0.0;
    std::from_chars(spelling.data(), spelling.data() + spelling.size(), value);
    return value;
}

TEST(DecimalFastPath, ShortNumbersAreOneExactOperation) {
    EXPECT_EQ(exactDecimalValue("1.3297"), 13297.0 / 10000.0);
    EXPECT_EQ(exactDecimalValue("0.1"), 0.1);
    EXPECT_EQ(exactDecimalValue("42"), 42.0);
    EXPECT_EQ(exactDecimalValue("5."), 5.0);
    EXPECT_EQ(exactDecimalValue(".25"), 0.25);
    EXPECT_EQ(exactDecimalValue("2.5e3"), 2500.0);
    EXPECT_EQ(exactDecimalValue("2.5E-3"), 0.0025);
    EXPECT_EQ(exactDecimalValue("1e+22"), 1e22);
    EXPECT_EQ(exactDecimalValue("9007199254740992"), 9007199254740992.0);  // 2^53
    // Leading zeros do not count as digits: 0.000001 is 1 / 10^6.
    EXPECT_EQ(exactDecimalValue("0.000001"), 1e-6);
}

TEST(DecimalFastPath, ZeroIsPositive) {
    const std::optional<double> zero = exactDecimalValue("0.0000");
    ASSERT_TRUE(zero);
    EXPECT_EQ(*zero, 0.0);
    EXPECT_FALSE(std::signbit(*zero));
}

TEST(DecimalFastPath, DeclinesWhatOneOperationCannotRound) {
    EXPECT_FALSE(exactDecimalValue("9007199254740993"));          // 2^53 + 1 has no exact double
    EXPECT_FALSE(exactDecimalValue("1e23"));                      // 10^23 is not a double
    EXPECT_FALSE(exactDecimalValue("1e-23"));
    EXPECT_FALSE(exactDecimalValue("0.12345678901234567890123"));  // more than 19 digits
    EXPECT_FALSE(exactDecimalValue("1e999999"));
    EXPECT_FALSE(exactDecimalValue("1e"));
    EXPECT_FALSE(exactDecimalValue("."));
    EXPECT_FALSE(exactDecimalValue("1.2.3"));
}

// Whatever it accepts, it gives the full conversion's double, bit for bit.
TEST(DecimalFastPath, AgreesWithFullConversion) {
    std::mt19937_64 random(7);
    int accepted = 0;
    for (int i = 0; i < 200000; ++i) {
        const int intDigits = int(random() % 8), fracDigits = int(random() % 12);
        std::string spelling;
        for (int d = 0; d < intDigits; ++d) spelling += char('0' + random() % 10);
        if (fracDigits > 0 || intDigits == 0) {
            spelling += '.';
            for (int d = 0; d < std::max(fracDigits, 1); ++d) spelling += char('0' + random() % 10);
        }
        if (random() % 4 == 0) {
            spelling += 'e';
            spelling += std::to_string(int(random() % 50) - 25);
        }
        const std::optional<double> fast = exactDecimalValue(spelling);
        if (!fast) continue;
        ++accepted;
        ASSERT_EQ(*fast, fullConversion(spelling)) << spelling;
    }
    EXPECT_GT(accepted, 150000);
}

}  // namespace
}  // namespace povtrace
