#include "parser/builtins.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <optional>
#include <string_view>

// Facts from povray 3.7.0, found by experiment (see tests/builtins_test.cpp) and in its source:
//   - Strings are sequences of UCS-2 code units that end at the first NUL: strlen("a\u0000b") is 1, and
//     chr(0) is the empty string. We hold strings as UTF-8 and count code points, which agrees for every
//     string the lexer can make from ASCII and \uXXXX escapes.
//   - Where a function wants a C string (val, file_exists, datetime's format), each non-ASCII character
//     becomes a space: val("\u00e912") is 12.
//   - Float arguments reject vectors and colours; vector arguments take a float (as <f,f,f>) and 2- or 3-d
//     vectors (padded with zeros), and reject colours and 4- or 5-d vectors.
//   - Domain errors: sqrt, ln, log, atan2(0,0) and pow(0,0) are errors; acos and asin clamp their argument
//     to [-1, 1] with a warning; everything else returns what the C library gives (NaN, inf), and so do we.
//   - min, max, the bitwise functions and concat take one or more arguments; select takes 3 or 4 floats.
//   - rand uses its own linear congruential generator, one state per seed() call.

namespace povtrace {

// ---------------------------------------------------------------------------------------------------
// Public helpers

int povrayInt(double value) {
    // x86's cvttsd2si gives INT_MIN for what does not fit; C++ leaves such a conversion undefined.
    if (!(value > -2147483649.0 && value < 2147483648.0)) return INT_MIN;
    return static_cast<int>(value);
}

bool BuiltinSignature::acceptsCount(std::size_t count) const {
    if (count < required.size()) return false;
    return variadic || count <= required.size() + optional.size();
}

ArgumentKind BuiltinSignature::argumentKind(std::size_t index) const {
    if (index < required.size()) return required[index];
    if (index - required.size() < optional.size()) return optional[index - required.size()];
    if (!optional.empty()) return optional.back();
    return required.empty() ? ArgumentKind::Any : required.back();
}

bool BuiltinContext::defaultFileExists(const std::string& name) {
    std::error_code ignored;
    return std::filesystem::is_regular_file(name, ignored);
}

double BuiltinContext::defaultNow() {
    // System time counts from 1970-01-01 UTC; `now` counts days from 2000-01-01, 10957 days later.
    const auto sinceEpoch = std::chrono::system_clock::now().time_since_epoch();
    const double seconds = std::chrono::duration<double>(sinceEpoch).count();
    return seconds / 86400.0 - 10957.0;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
// POV-Ray's M_PI_180, written as a literal; pi / 180 computed in double can differ in the last bit.
constexpr double kRadiansPerDegree = 0.01745329251994329576;
// POV-Ray's EPSILON: atan2 is a domain error when both arguments are within it of zero.
constexpr double kEpsilon = 1.0e-10;

// ---------------------------------------------------------------------------------------------------
// Strings as povray sees them

// How many continuation bytes follow a UTF-8 lead byte: 0 for ASCII and for bytes that lead nothing.
int continuationBytes(unsigned lead) {
    if (lead >= 0xC0 && lead < 0xE0) return 1;
    if (lead >= 0xE0 && lead < 0xF0) return 2;
    if (lead >= 0xF0 && lead < 0xF8) return 3;
    return 0;
}

// The code points of UTF-8 `text` up to its first NUL. A byte that starts no valid sequence counts as one
// character of its own value, so that malformed text still has a length.
std::u32string decode(std::string_view text) {
    std::u32string out;
    for (std::size_t i = 0; i < text.size();) {
        const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
        const unsigned lead = byte(i);
        const int extra = continuationBytes(lead);
        char32_t codePoint = lead;
        std::size_t used = 1;
        if (extra > 0 && i + extra < text.size()) {
            char32_t decoded = lead & (0x7Fu >> (extra + 1));
            bool valid = true;
            for (int k = 1; k <= extra && valid; ++k) {
                valid = (byte(i + k) & 0xC0) == 0x80;
                decoded = (decoded << 6) | (byte(i + k) & 0x3F);
            }
            if (valid) {
                codePoint = decoded;
                used += extra;
            }
        }
        if (codePoint == 0) break;
        out += codePoint;
        i += used;
    }
    return out;
}

std::string encode(std::u32string_view codePoints) {
    std::string out;
    for (const char32_t c : codePoints) {
        if (c < 0x80) {
            out += static_cast<char>(c);
        } else if (c < 0x800) {
            out += static_cast<char>(0xC0 | (c >> 6));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
            out += static_cast<char>(0xE0 | (c >> 12));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (c >> 18));
            out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        }
    }
    return out;
}

// The string as povray hands it to C functions: each non-ASCII character becomes a space.
std::string toCString(std::string_view text) {
    std::string out;
    for (const char32_t c : decode(text)) out += c < 0x80 ? static_cast<char>(c) : ' ';
    return out;
}

bool isAscii(std::u32string_view codePoints) {
    return std::all_of(codePoints.begin(), codePoints.end(), [](char32_t c) { return c < 0x80; });
}

// ---------------------------------------------------------------------------------------------------
// One call: its arguments, already checked against the signature, and how to report.

class Call {
  public:
    Call(Keyword keyword, const std::vector<Value>& arguments, SourceLocation where, BuiltinContext& context)
        : name_(keywordName(keyword)), arguments_(arguments), where_(where), context_(context) {}

    std::size_t count() const { return arguments_.size(); }
    const Value& value(std::size_t i) const { return arguments_[i]; }
    double number(std::size_t i) const { return arguments_[i].number(); }
    int integer(std::size_t i) const { return povrayInt(number(i)); }
    glm::dvec3 vector(std::size_t i) const { return arguments_[i].asVector(3).xyz(); }
    const std::string& text(std::size_t i) const { return arguments_[i].string(); }
    BuiltinContext& context() const { return context_; }

    [[noreturn]] void fail(const std::string& message) const {
        throw SceneError(where_, std::string(name_) + ": " + message);
    }
    void warn(const std::string& message) const {
        context_.warnings.push_back({Severity::Warning, where_, std::string(name_) + ": " + message});
    }

  private:
    std::string_view name_;
    const std::vector<Value>& arguments_;
    SourceLocation where_;
    BuiltinContext& context_;
};

// A number as messages show it: "-1", "0.5", "1e+300".
std::string show(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
}

// ---------------------------------------------------------------------------------------------------
// Float functions

Value clampedInverseTrig(const Call& call, double (*function)(double)) {
    // povray warns and clamps where C's acos and asin would return NaN.
    double x = call.number(0);
    if (x > 1.0 || x < -1.0) {
        const double clamped = x > 1.0 ? 1.0 : -1.0;
        call.warn("argument " + show(x) + " is outside [-1, 1]; using " + show(clamped));
        x = clamped;
    }
    return function(x);
}

Value evaluateAcos(const Call& call) {
    return clampedInverseTrig(call, [](double x) { return std::acos(x); });
}
Value evaluateAsin(const Call& call) {
    return clampedInverseTrig(call, [](double x) { return std::asin(x); });
}

Value evaluateAtan2(const Call& call) {
    const double y = call.number(0), x = call.number(1);
    if (!(std::fabs(y) > kEpsilon) && !(std::fabs(x) > kEpsilon)) {
        call.fail("both arguments are zero (within 1e-10), which gives no angle");
    }
    return std::atan2(y, x);
}

Value evaluateLogarithm(const Call& call, double (*function)(double)) {
    const double x = call.number(0);
    if (x <= 0.0) call.fail("argument must be positive, not " + show(x));
    return function(x);
}
Value evaluateLn(const Call& call) {
    return evaluateLogarithm(call, [](double x) { return std::log(x); });
}
Value evaluateLog(const Call& call) {
    return evaluateLogarithm(call, [](double x) { return std::log10(x); });
}

Value evaluateSqrt(const Call& call) {
    const double x = call.number(0);
    if (x < 0.0) call.fail("argument must not be negative, not " + show(x));
    return std::sqrt(x);
}

Value evaluatePow(const Call& call) {
    const double base = call.number(0), exponent = call.number(1);
    if (base == 0.0 && exponent == 0.0) call.fail("0 to the power 0 is undefined");
    return std::pow(base, exponent);
}

// div truncates the quotient through int, so div(5, 0) is INT_MIN rather than an error.
Value evaluateDiv(const Call& call) { return double(povrayInt(call.number(0) / call.number(1))); }
Value evaluateInt(const Call& call) { return double(call.integer(0)); }

// min and max fold from the left with std::min and std::max, which decides what a NaN does:
// max(nan, 1) is nan, max(1, nan) is 1, as in povray.
Value evaluateMin(const Call& call) {
    double result = call.number(0);
    for (std::size_t i = 1; i < call.count(); ++i) result = std::min(result, call.number(i));
    return result;
}
Value evaluateMax(const Call& call) {
    double result = call.number(0);
    for (std::size_t i = 1; i < call.count(); ++i) result = std::max(result, call.number(i));
    return result;
}

Value foldBits(const Call& call, int (*combine)(int, int)) {
    int result = call.integer(0);
    for (std::size_t i = 1; i < call.count(); ++i) result = combine(result, call.integer(i));
    return double(result);
}
Value evaluateBitwiseAnd(const Call& call) {
    return foldBits(call, [](int a, int b) { return a & b; });
}
Value evaluateBitwiseOr(const Call& call) {
    return foldBits(call, [](int a, int b) { return a | b; });
}
Value evaluateBitwiseXor(const Call& call) {
    return foldBits(call, [](int a, int b) { return a ^ b; });
}

// select(x, negative, zero [, positive]); with three arguments, zero covers positive x too. A NaN x
// is neither below nor equal to zero, so it takes the last argument.
Value evaluateSelect(const Call& call) {
    const double x = call.number(0);
    if (x < 0.0) return call.number(1);
    if (call.count() == 3 || x == 0.0) return call.number(2);
    return call.number(3);
}

// seed(n) starts a new stream with state (unsigned)(int)n and returns its number, from 0 on.
Value evaluateSeed(const Call& call) {
    auto& streams = call.context().randomStreams;
    streams.push_back(static_cast<std::uint32_t>(call.integer(0)));
    return double(streams.size() - 1);
}

// POV-Ray's generator: state = state * 1812433253 + 12345 modulo 2^32, and the value is the new state
// divided by 2^32 - 1, so 1.0 itself can come out.
Value evaluateRand(const Call& call) {
    auto& streams = call.context().randomStreams;
    const int stream = call.integer(0);
    if (stream < 0 || static_cast<std::size_t>(stream) >= streams.size()) {
        call.fail(streams.empty() ? "no random stream " + std::to_string(stream) + " (call seed() first)"
                                  : "no random stream " + std::to_string(stream) + "; seed() has made " +
                                        std::to_string(streams.size()));
    }
    std::uint32_t& state = streams[stream];
    state = state * 1812433253u + 12345u;
    return double(state) / 4294967295.0;
}

// ---------------------------------------------------------------------------------------------------
// Functions of strings that give floats

Value evaluateAsc(const Call& call) {
    const std::u32string units = decode(call.text(0));
    return units.empty() ? 0.0 : double(units.front());
}

Value evaluateStrlen(const Call& call) { return double(decode(call.text(0)).size()); }

// The difference of the first code units that differ, as povray's UCS-2 strcmp gives it: strcmp("a",
// "c") is -2 and strcmp("abc", "ab") is 99 ('c' against the end).
Value evaluateStrcmp(const Call& call) {
    const std::u32string a = decode(call.text(0)), b = decode(call.text(1));
    for (std::size_t i = 0;; ++i) {
        const long long unitA = i < a.size() ? a[i] : 0, unitB = i < b.size() ? b[i] : 0;
        if (unitA != unitB || unitA == 0) return double(unitA - unitB);
    }
}

// C's atof: leading blanks, then as much of a number as there is ("12.5abc" is 12.5, "abc" is 0); it
// also reads hexadecimal ("0x1A" is 26), "inf" and "nan".
Value evaluateVal(const Call& call) { return std::atof(toCString(call.text(0)).c_str()); }

Value evaluateFileExists(const Call& call) {
    return call.context().fileExists(toCString(call.text(0))) ? 1.0 : 0.0;
}

// ---------------------------------------------------------------------------------------------------
// Vector functions, computed in the order povray computes them so that results agree to the last bit.

using Matrix = std::array<std::array<double, 4>, 4>;  // row-vector convention: p' = p * M

Matrix identity() {
    Matrix m{};
    for (int i = 0; i < 4; ++i) m[i][i] = 1.0;
    return m;
}

Matrix multiply(const Matrix& a, const Matrix& b) {
    Matrix result{};
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            result[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j];
        }
    }
    return result;
}

glm::dvec3 transformPoint(const glm::dvec3& p, const Matrix& m) {
    // The translation row is added even though it is zero: it turns -0 into +0, as in povray.
    glm::dvec3 result;
    for (int i = 0; i < 3; ++i) result[i] = p.x * m[0][i] + p.y * m[1][i] + p.z * m[2][i] + m[3][i];
    return result;
}

// povray divides by the length as a multiplication by its reciprocal.
glm::dvec3 normalized(const glm::dvec3& v) {
    const double inverse = 1.0 / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return {v.x * inverse, v.y * inverse, v.z * inverse};
}

// The rotation `rotate <a, b, c>` performs: about x by a degrees, then y by b, then z by c.
Matrix rotationMatrix(const glm::dvec3& degrees) {
    const glm::dvec3 radians = degrees * kRadiansPerDegree;
    const double cx = std::cos(radians.x), sx = std::sin(radians.x);
    const double cy = std::cos(radians.y), sy = std::sin(radians.y);
    const double cz = std::cos(radians.z), sz = std::sin(radians.z);
    // povray writes the negated sines as 0.0 - s, which makes -0 of a zero sine +0.
    Matrix m = identity();
    m[1][1] = cx;
    m[2][2] = cx;
    m[1][2] = sx;
    m[2][1] = 0.0 - sx;
    Matrix aboutY = identity();
    aboutY[0][0] = cy;
    aboutY[2][2] = cy;
    aboutY[0][2] = 0.0 - sy;
    aboutY[2][0] = sy;
    m = multiply(m, aboutY);
    Matrix aboutZ = identity();
    aboutZ[0][0] = cz;
    aboutZ[1][1] = cz;
    aboutZ[0][1] = sz;
    aboutZ[1][0] = 0.0 - sz;
    return multiply(m, aboutZ);
}

// Rotation by `radians` about `axis` (Faux and Pratt's formula, as povray has it). A zero axis is not an
// error: its normalization divides by zero and every component comes out NaN, as in povray.
Matrix axisRotationMatrix(const glm::dvec3& axis, double radians) {
    const glm::dvec3 v = normalized(axis);
    const double c = std::cos(radians), s = std::sin(radians);
    Matrix m = identity();
    m[0][0] = v.x * v.x + c * (1.0 - v.x * v.x);
    m[0][1] = v.x * v.y * (1.0 - c) + v.z * s;
    m[0][2] = v.x * v.z * (1.0 - c) - v.y * s;
    m[1][0] = v.x * v.y * (1.0 - c) - v.z * s;
    m[1][1] = v.y * v.y + c * (1.0 - v.y * v.y);
    m[1][2] = v.y * v.z * (1.0 - c) + v.x * s;
    m[2][0] = v.x * v.z * (1.0 - c) + v.y * s;
    m[2][1] = v.y * v.z * (1.0 - c) - v.x * s;
    m[2][2] = v.z * v.z + c * (1.0 - v.z * v.z);
    return m;
}

Value vectorValue(const glm::dvec3& v) { return VectorValue::of(v); }

Value evaluateVrotate(const Call& call) {
    return vectorValue(transformPoint(call.vector(0), rotationMatrix(call.vector(1))));
}

Value evaluateVaxisRotate(const Call& call) {
    const Matrix m = axisRotationMatrix(call.vector(1), call.number(2) * kRadiansPerDegree);
    return vectorValue(transformPoint(call.vector(0), m));
}

Value evaluateVcross(const Call& call) {
    const glm::dvec3 a = call.vector(0), b = call.vector(1);
    return vectorValue({a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x});
}

Value evaluateVdot(const Call& call) {
    const glm::dvec3 a = call.vector(0), b = call.vector(1);
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

Value evaluateVlength(const Call& call) {
    const glm::dvec3 v = call.vector(0);
    return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

// Only an exactly zero vector is caught; one so short that its length underflows to zero comes out
// inf or NaN, as in povray (vnormalize(1e-200) is <inf,inf,inf>).
Value evaluateVnormalize(const Call& call) {
    const glm::dvec3 v = call.vector(0);
    if (v.x == 0.0 && v.y == 0.0 && v.z == 0.0) {
        call.warn("normalizing a zero-length vector gives <0,0,0>");
        return vectorValue(glm::dvec3(0.0));
    }
    return vectorValue(normalized(v));
}

// ---------------------------------------------------------------------------------------------------
// String functions

// The printf conversion that str and vstr build from their length and precision arguments: a positive
// length is a minimum width, a negative one a width padded with zeros, and zero none; a negative
// precision leaves printf's default of six digits.
std::string numberFormat(int length, int precision, char conversion) {
    std::string format = "%";
    if (length > 0) format += std::to_string(length);
    if (length < 0) format += '0' + std::to_string(-static_cast<long long>(length));
    if (precision >= 0) format += '.' + std::to_string(precision);
    format += conversion;
    return format;
}

// Formats with `format` when the text has fewer than `limit` characters; nullopt otherwise.
std::optional<std::string> formatWithin(const std::string& format, double value, std::size_t limit) {
    std::string buffer(limit, '\0');
    const int written = std::snprintf(buffer.data(), limit, format.c_str(), value);
    if (written < 0 || static_cast<std::size_t>(written) >= limit) return std::nullopt;
    buffer.resize(written);
    return buffer;
}

// str(value, length, precision). povray formats into 255 characters with %f; when that does not fit it
// tries %g with the same width and precision, and when that does not fit either it gives "<invalid>".
// So str(1e300, 0, 2) is "1e+300" and str(1, 255, 0) is "<invalid>".
std::string formatStr(double value, int length, int precision) {
    constexpr std::size_t kLimit = 255;
    const std::string invalid = "<invalid>";
    // Shortcuts that give what povray gives without formatting millions of characters: a width of 255 or
    // more fills the buffer in both conversions, and %f with 253 digits or more does.
    if (length >= int(kLimit) || length <= -int(kLimit)) return invalid;
    if (precision < 253) {
        if (auto text = formatWithin(numberFormat(length, precision, 'f'), value, kLimit)) return *text;
    }
    // %g strips trailing zeros, and no double has 800 significant digits, so more precision than that
    // changes nothing.
    if (auto text = formatWithin(numberFormat(length, std::min(precision, 800), 'g'), value, kLimit)) {
        return *text;
    }
    return invalid;
}

Value evaluateStr(const Call& call) { return formatStr(call.number(0), call.integer(1), call.integer(2)); }

// vstr(dimensions, vector, separator, length, precision). The dimensions are clamped to 2..5. The vector
// is taken as it is, without promotion: vstr(3, 5, ...) is "5, 0, 0" where <5,5,5> might be expected,
// and a colour shows its five channels. Each component is formatted as str's %f, without the %g fallback.
Value evaluateVstr(const Call& call) {
    const int dimensions = std::clamp(call.integer(0), 2, 5);
    const Value& vector = call.value(1);
    std::array<double, 5> components{};
    if (vector.isFloat()) components[0] = vector.number();
    if (vector.isVector()) components = vector.asVector(5).components;
    if (vector.isColor()) components = vector.color().channels;

    // povray formats each component into 768 characters and overflows that buffer beyond; we refuse.
    constexpr std::size_t kLimit = 768;
    const int length = call.integer(3), precision = call.integer(4);
    if (length >= int(kLimit) || length <= -int(kLimit) || precision >= int(kLimit)) {
        call.fail("a component would take more than " + std::to_string(kLimit - 1) + " characters");
    }
    const std::string format = numberFormat(length, precision, 'f');
    std::string result;
    for (int i = 0; i < dimensions; ++i) {
        if (i > 0) result += encode(decode(call.text(2)));
        const auto text = formatWithin(format, components[i], kLimit);
        if (!text)
            call.fail("a component would take more than " + std::to_string(kLimit - 1) + " characters");
        result += *text;
    }
    return result;
}

Value evaluateConcat(const Call& call) {
    std::u32string result;
    for (std::size_t i = 0; i < call.count(); ++i) result += decode(call.text(i));
    return encode(result);
}

Value evaluateChr(const Call& call) {
    const int code = call.integer(0);
    if (code < 0 || code > 65535) call.fail(std::to_string(code) + " is not a character code (0 to 65535)");
    return encode(std::u32string(code == 0 ? 0 : 1, char32_t(code)));  // NUL ends a string: chr(0) is ""
}

// substr(text, start, length), 1-based. povray accepts start + length - 1 up to the string's length, so
// substr("hello", 6, 0) is "". It also accepts start 0, reading before the string; what it gives then is
// undefined, and was "" whenever we tried, so we give "".
Value evaluateSubstr(const Call& call) {
    const std::u32string text = decode(call.text(0));
    const long long start = call.integer(1), length = call.integer(2);
    if (start < 0 || length < 0) call.fail("the start and the length must not be negative");
    if (start + length - 1 > static_cast<long long>(text.size())) {
        call.fail("start " + std::to_string(start) + " and length " + std::to_string(length) +
                  " go past the end of a string of " + std::to_string(text.size()) + " characters");
    }
    if (start == 0) return std::string();
    return encode(text.substr(start - 1, length));
}

// strupr and strlwr change ASCII letters only, and warn when there is anything else, as povray does.
Value changeCase(const Call& call, char32_t from, char32_t to) {
    std::u32string text = decode(call.text(0));
    if (!isAscii(text)) call.warn("non-ASCII characters are left as they are");
    for (char32_t& c : text) {
        if (c >= from && c <= from + 25) c = c - from + to;
    }
    return encode(text);
}
Value evaluateStrupr(const Call& call) { return changeCase(call, U'a', U'A'); }
Value evaluateStrlwr(const Call& call) { return changeCase(call, U'A', U'a'); }

// povray passes what strftime writes through its decoding of string literals once more: bytes beyond
// ASCII become spaces, and escapes are decoded, so a format "a\\tb" (the characters a, \, t, b) gives a
// tab, and one with a lone backslash at the end, or an unknown escape, is an error.
std::string decodeEscapes(const Call& call, std::string text) {
    for (char& c : text) {
        if (static_cast<unsigned char>(c) >= 0x80) c = ' ';
    }
    std::u32string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\\') {
            out += char32_t(text[i]);
            continue;
        }
        if (++i == text.size()) call.fail("the formatted text ends in a backslash");
        switch (text[i]) {
        case 'a': out += U'\a'; break;
        case 'b': out += U'\b'; break;
        case 'f': out += U'\f'; break;
        case 'n': out += U'\n'; break;
        case 'r': out += U'\r'; break;
        case 't': out += U'\t'; break;
        case 'v': out += U'\v'; break;
        case '\'': out += U'\''; break;
        case '\\': out += U'\\'; break;
        case 'u': {
            // povray takes the next four characters whatever they are, reads them with strtoul, and keeps
            // the low 16 bits.
            if (i + 4 >= text.size()) call.fail("the formatted text ends inside a \\u escape");
            const std::string digits = text.substr(i + 1, 4);
            out += char32_t(std::strtoul(digits.c_str(), nullptr, 16) & 0xFFFF);
            i += 4;
            break;
        }
        default: call.fail(std::string("the formatted text has an unknown escape \\") + text[i]);
        }
    }
    return encode(out);
}

// The proleptic Gregorian date of a day count from 1970-01-01 (H. Hinnant's days_from_civil, inverted).
std::tm civilFromDays(long long days) {
    const long long shifted = days + 719468;
    const long long era = (shifted >= 0 ? shifted : shifted - 146096) / 146097;
    const long long dayOfEra = shifted - era * 146097;
    const long long yearOfEra = (dayOfEra - dayOfEra / 1460 + dayOfEra / 36524 - dayOfEra / 146096) / 365;
    const long long dayOfYear = dayOfEra - (365 * yearOfEra + yearOfEra / 4 - yearOfEra / 100);
    const long long monthIndex = (5 * dayOfYear + 2) / 153;  // March is 0
    const long long month = monthIndex < 10 ? monthIndex + 3 : monthIndex - 9;
    const long long year = yearOfEra + era * 400 + (month <= 2 ? 1 : 0);
    std::tm t{};
    t.tm_year = int(year - 1900);
    t.tm_mon = int(month - 1);
    t.tm_mday = int(dayOfYear - (153 * monthIndex + 2) / 5 + 1);
    t.tm_wday = int(((days % 7) + 11) % 7);  // 1970-01-01 was a Thursday (4)
    const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    constexpr int kDaysBeforeMonth[] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
    t.tm_yday = kDaysBeforeMonth[t.tm_mon] + t.tm_mday - 1 + (leap && t.tm_mon > 1 ? 1 : 0);
    return t;
}

// datetime(days [, format]): days since 2000-01-01 00:00 UTC, rounded to the second, shown by strftime
// in UTC. The default format is "%Y-%m-%d %H:%M:%SZ".
Value evaluateDatetime(const Call& call) {
    constexpr int kMaxLength = 200;  // povray's buffer: the format and the result must fit in it
    std::string format = "%Y-%m-%d %H:%M:%SZ";
    if (call.count() == 2) {
        format = toCString(call.text(1));
        if (format.empty()) call.fail("the format string is empty");
        if (format.size() > kMaxLength) call.fail("the format string is longer than 200 characters");
    }

    // Boost, which povray uses for the conversion, knows years 1400 to 9999 only and fails beyond. (Far
    // beyond, around 100 million days, its arithmetic overflows and povray prints nonsense instead.)
    const double seconds = std::floor((call.number(0) + 10957.0) * 86400.0 + 0.5);
    constexpr double kFirst = -17987443200.0;  // 1400-01-01 00:00:00 UTC, in seconds from 1970
    constexpr double kEnd = 253402300800.0;    // 10000-01-01 00:00:00 UTC
    if (!(seconds >= kFirst && seconds < kEnd)) call.fail("the date is outside the years 1400 to 9999");
    const auto timestamp = static_cast<long long>(seconds);
    const long long days = (timestamp >= 0 ? timestamp : timestamp - 86399) / 86400;
    const long long secondOfDay = timestamp - days * 86400;
    std::tm t = civilFromDays(days);
    t.tm_hour = int(secondOfDay / 3600);
    t.tm_min = int(secondOfDay / 60 % 60);
    t.tm_sec = int(secondOfDay % 60);
    // Boost's to_tm says daylight saving is unknown, so glibc's %z and %Z print nothing (and a format of
    // just "%Z" is an error, for want of output). Time names are the "C" locale's: povtrace never calls
    // setlocale, where povray takes LC_TIME from the environment.
    t.tm_isdst = -1;

    char buffer[kMaxLength + 1];
    const std::size_t written = std::strftime(buffer, kMaxLength, format.c_str(), &t);
    if (written == 0) call.fail("the format gives no text, or more than 199 characters");
    return decodeEscapes(call, std::string(buffer, written));
}

// ---------------------------------------------------------------------------------------------------
// The table

using Evaluate = Value (*)(const Call&);

struct Builtin {
    BuiltinSignature signature;
    Evaluate evaluate;
};

constexpr auto F = ArgumentKind::Float;
constexpr auto V = ArgumentKind::Vector;
constexpr auto S = ArgumentKind::String;
constexpr auto A = ArgumentKind::Any;

// A function of floats, computed by the C library function `function`.
template <double (*function)(double)> Value viaLibm(const Call& call) { return function(call.number(0)); }

// The libm overloads do not convert to a plain function pointer without help.
double cAbs(double x) { return std::fabs(x); }
double cAcosh(double x) { return std::acosh(x); }
double cAsinh(double x) { return std::asinh(x); }
double cAtan(double x) { return std::atan(x); }
double cAtanh(double x) { return std::atanh(x); }
double cCeil(double x) { return std::ceil(x); }
double cCos(double x) { return std::cos(x); }
double cCosh(double x) { return std::cosh(x); }
double cExp(double x) { return std::exp(x); }
double cFloor(double x) { return std::floor(x); }
double cSin(double x) { return std::sin(x); }
double cSinh(double x) { return std::sinh(x); }
double cTan(double x) { return std::tan(x); }
double cTanh(double x) { return std::tanh(x); }
double toDegrees(double x) { return x / kRadiansPerDegree; }  // povray divides by M_PI_180
double toRadians(double x) { return x * kRadiansPerDegree; }

Value evaluateFmod(const Call& call) { return std::fmod(call.number(0), call.number(1)); }  // C's sign rules

// The constant vectors x, y, z (3-d), u, v (2-d) and t (4-d): component `axis` of `size` is 1.
template <int size, int axis> Value unitVector(const Call&) {
    VectorValue v;
    v.size = size;
    v[axis] = 1.0;
    return v;
}

// The table's four shapes of entry.
Builtin fixed(Keyword keyword, std::vector<ArgumentKind> kinds, Evaluate evaluate) {
    BuiltinSignature signature;
    signature.keyword = keyword;
    signature.required = std::move(kinds);
    return {std::move(signature), evaluate};
}

Builtin withOptional(Keyword keyword, std::vector<ArgumentKind> required, std::vector<ArgumentKind> optional,
                     Evaluate evaluate) {
    Builtin builtin = fixed(keyword, std::move(required), evaluate);
    builtin.signature.optional = std::move(optional);
    return builtin;
}

// One or more arguments of one kind.
Builtin repeating(Keyword keyword, ArgumentKind kind, Evaluate evaluate) {
    Builtin builtin = fixed(keyword, {kind}, evaluate);
    builtin.signature.variadic = true;
    return builtin;
}

// A keyword that is a value by itself, without parentheses.
Builtin constantBuiltin(Keyword keyword, Evaluate evaluate) {
    Builtin builtin = fixed(keyword, {}, evaluate);
    builtin.signature.parenthesized = false;
    return builtin;
}

const std::vector<Builtin>& builtinTable() {
    static const std::vector<Builtin> table = {
        // Float functions
        fixed(Keyword::Abs, {F}, viaLibm<cAbs>),
        fixed(Keyword::Acos, {F}, evaluateAcos),
        fixed(Keyword::Acosh, {F}, viaLibm<cAcosh>),
        fixed(Keyword::Asin, {F}, evaluateAsin),
        fixed(Keyword::Asinh, {F}, viaLibm<cAsinh>),
        fixed(Keyword::Atan, {F}, viaLibm<cAtan>),
        fixed(Keyword::Atan2, {F, F}, evaluateAtan2),
        fixed(Keyword::Atanh, {F}, viaLibm<cAtanh>),
        repeating(Keyword::BitwiseAnd, F, evaluateBitwiseAnd),
        repeating(Keyword::BitwiseOr, F, evaluateBitwiseOr),
        repeating(Keyword::BitwiseXor, F, evaluateBitwiseXor),
        fixed(Keyword::Ceil, {F}, viaLibm<cCeil>),
        fixed(Keyword::Cos, {F}, viaLibm<cCos>),
        fixed(Keyword::Cosh, {F}, viaLibm<cCosh>),
        fixed(Keyword::Degrees, {F}, viaLibm<toDegrees>),
        fixed(Keyword::Div, {F, F}, evaluateDiv),
        fixed(Keyword::Exp, {F}, viaLibm<cExp>),
        fixed(Keyword::Floor, {F}, viaLibm<cFloor>),
        fixed(Keyword::Int, {F}, evaluateInt),
        fixed(Keyword::Ln, {F}, evaluateLn),
        fixed(Keyword::Log, {F}, evaluateLog),
        repeating(Keyword::Max, F, evaluateMax),
        repeating(Keyword::Min, F, evaluateMin),
        fixed(Keyword::Mod, {F, F}, evaluateFmod),
        fixed(Keyword::Pow, {F, F}, evaluatePow),
        fixed(Keyword::Radians, {F}, viaLibm<toRadians>),
        fixed(Keyword::Rand, {F}, evaluateRand),
        fixed(Keyword::Seed, {F}, evaluateSeed),
        withOptional(Keyword::Select, {F, F, F}, {F}, evaluateSelect),
        fixed(Keyword::Sin, {F}, viaLibm<cSin>),
        fixed(Keyword::Sinh, {F}, viaLibm<cSinh>),
        fixed(Keyword::Sqrt, {F}, evaluateSqrt),
        fixed(Keyword::Tan, {F}, viaLibm<cTan>),
        fixed(Keyword::Tanh, {F}, viaLibm<cTanh>),
        // Floats from strings and vectors
        fixed(Keyword::Asc, {S}, evaluateAsc),
        fixed(Keyword::FileExists, {S}, evaluateFileExists),
        fixed(Keyword::Strcmp, {S, S}, evaluateStrcmp),
        fixed(Keyword::Strlen, {S}, evaluateStrlen),
        fixed(Keyword::Val, {S}, evaluateVal),
        fixed(Keyword::Vdot, {V, V}, evaluateVdot),
        fixed(Keyword::Vlength, {V}, evaluateVlength),
        // Vector functions
        fixed(Keyword::VaxisRotate, {V, V, F}, evaluateVaxisRotate),
        fixed(Keyword::Vcross, {V, V}, evaluateVcross),
        fixed(Keyword::Vnormalize, {V}, evaluateVnormalize),
        fixed(Keyword::Vrotate, {V, V}, evaluateVrotate),
        // String functions
        fixed(Keyword::Chr, {F}, evaluateChr),
        repeating(Keyword::Concat, S, evaluateConcat),
        withOptional(Keyword::Datetime, {F}, {S}, evaluateDatetime),
        fixed(Keyword::Str, {F, F, F}, evaluateStr),
        fixed(Keyword::Strlwr, {S}, evaluateStrlwr),
        fixed(Keyword::Strupr, {S}, evaluateStrupr),
        fixed(Keyword::Substr, {S, F, F}, evaluateSubstr),
        fixed(Keyword::Vstr, {F, A, S, F, F}, evaluateVstr),
        // Constants. tau is reserved from POV-Ray 3.7.1 on (3.7.0 does not know it). u and v are 2-d
        // vectors and t is 4-d, as povray 3.7.0 shows them.
        constantBuiltin(Keyword::Pi, [](const Call&) -> Value { return kPi; }),
        constantBuiltin(Keyword::Tau, [](const Call&) -> Value { return 2.0 * kPi; }),
        constantBuiltin(Keyword::True, [](const Call&) -> Value { return 1.0; }),
        constantBuiltin(Keyword::Yes, [](const Call&) -> Value { return 1.0; }),
        constantBuiltin(Keyword::On, [](const Call&) -> Value { return 1.0; }),
        constantBuiltin(Keyword::False, [](const Call&) -> Value { return 0.0; }),
        constantBuiltin(Keyword::No, [](const Call&) -> Value { return 0.0; }),
        constantBuiltin(Keyword::Off, [](const Call&) -> Value { return 0.0; }),
        constantBuiltin(Keyword::Now, [](const Call& call) -> Value { return call.context().now(); }),
        constantBuiltin(Keyword::X, unitVector<3, 0>),
        constantBuiltin(Keyword::Y, unitVector<3, 1>),
        constantBuiltin(Keyword::Z, unitVector<3, 2>),
        constantBuiltin(Keyword::U, unitVector<2, 0>),
        constantBuiltin(Keyword::V, unitVector<2, 1>),
        constantBuiltin(Keyword::T, unitVector<4, 3>),
    };
    return table;
}

// The table entry for each keyword, or nullptr.
const Builtin* lookup(Keyword keyword) {
    static const auto byKeyword = [] {
        std::array<const Builtin*, static_cast<std::size_t>(Keyword::Count)> index{};
        for (const Builtin& builtin : builtinTable())
            index[static_cast<std::size_t>(builtin.signature.keyword)] = &builtin;
        return index;
    }();
    const auto i = static_cast<std::size_t>(keyword);
    return i < byKeyword.size() ? byKeyword[i] : nullptr;
}

std::string describeCount(const BuiltinSignature& signature) {
    const std::size_t least = signature.required.size();
    const auto plural = [](std::size_t n) {
        return std::to_string(n) + (n == 1 ? " argument" : " arguments");
    };
    if (signature.variadic) return "at least " + plural(least);
    if (signature.optional.empty()) return plural(least);
    const std::size_t most = least + signature.optional.size();
    return std::to_string(least) + (most == least + 1 ? " or " : " to ") + plural(most);
}

// What a value is, for messages: "a float", "a 4-d vector", "a color", "an array".
std::string describeKind(const Value& value) {
    const std::string kind =
        value.isVector() ? std::to_string(value.vector().size) + "-d vector" : value.kindName();
    return (std::string_view("aeiou").find(kind.front()) == std::string_view::npos ? "a " : "an ") + kind;
}

// Checks argument `index` against `kind`; throws a SceneError naming the function when it does not fit.
void checkArgument(std::string_view name, std::size_t index, ArgumentKind kind, const Value& value,
                   SourceLocation where) {
    const auto reject = [&](std::string_view wanted) {
        throw SceneError(where, std::string(name) + ": argument " + std::to_string(index + 1) + " must be " +
                                    std::string(wanted) + ", not " + describeKind(value));
    };
    switch (kind) {
    case ArgumentKind::Float:
        if (!value.isFloat()) reject("a float");
        break;
    case ArgumentKind::Vector:
        if (!value.isFloat() && !(value.isVector() && value.vector().size <= 3))
            reject("a 2-d or 3-d vector");
        break;
    case ArgumentKind::String:
        if (!value.isString()) reject("a string");
        break;
    case ArgumentKind::Any:
        if (!value.isNumeric()) reject("a float, vector or color");
        break;
    }
}

}  // namespace

const BuiltinSignature* findBuiltin(Keyword keyword) {
    const Builtin* builtin = lookup(keyword);
    return builtin ? &builtin->signature : nullptr;
}

Value callBuiltin(Keyword keyword, const std::vector<Value>& arguments, SourceLocation where,
                  BuiltinContext& context) {
    const Builtin* builtin = lookup(keyword);
    const std::string name(keywordName(keyword));
    if (!builtin) throw SceneError(where, "'" + name + "' is not a built-in function");
    const BuiltinSignature& signature = builtin->signature;
    if (!signature.acceptsCount(arguments.size())) {
        if (!signature.parenthesized) throw SceneError(where, name + " takes no arguments");
        throw SceneError(where, name + ": expects " + describeCount(signature) + ", got " +
                                    std::to_string(arguments.size()));
    }
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        checkArgument(name, i, signature.argumentKind(i), arguments[i], where);
    }
    return builtin->evaluate(Call(keyword, arguments, where, context));
}

}  // namespace povtrace
