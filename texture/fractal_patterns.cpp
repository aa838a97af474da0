// The fractal patterns: mandel and julia (exponent 2 to 33) and the two magnet formulas in their
// mandel and julia forms, projected onto the x-y plane, as POV-Ray 3.7 computes them. A point that
// escapes takes its exterior value, one that does not within the iterations its interior value.

#include "texture/pattern_functions.h"

#include <array>
#include <cmath>

namespace povtrace {

namespace {

constexpr int kMaxExponent = 33;

// Rows 0 to 33 of Pascal's triangle, one after another, each coefficient k of row n negated when
// bit 1 of k is set: the real and imaginary parts of i^k, which expanding (a + bi)^n needs.
std::array<int, (kMaxExponent + 1) * (kMaxExponent + 2) / 2> buildBinomials() {
    std::array<int, (kMaxExponent + 1) * (kMaxExponent + 2) / 2> table{};
    std::size_t at = 0;
    table[at++] = 1;
    for (std::size_t n = 1; n <= kMaxExponent; ++n) {
        table[at++] = 1;
        for (std::size_t k = 1; k < n; ++k, ++at) table[at] = table[at - (n + 1)] + table[at - n];
        table[at++] = 1;
    }
    for (std::size_t n = 1; n <= kMaxExponent; ++n)
        for (std::size_t k = 1; k <= n; ++k)
            if (k & 2) table[n * (n + 1) / 2 + k] = -table[n * (n + 1) / 2 + k];
    return table;
}

const int* binomialRow(int n) {
    static const auto table = buildBinomials();
    return table.data() + std::size_t(n) * std::size_t(n + 1) / 2;
}

double exteriorValue(const FractalParameters& f, int iterations, double a, double b) {
    const double k = f.exteriorFactor;
    switch (f.exteriorType) {
    case 0: return k;
    case 1: return double(iterations) / double(f.iterations);
    case 2: return a * k;
    case 3: return b * k;
    case 4: return a * a * k;
    case 5: return b * b * k;
    case 6: return std::sqrt(a * a + b * b) * k;
    case 7: return double(unsigned(iterations) % unsigned(k)) / k;        // 0 to (n-1)/n
    case 8: return double(unsigned(iterations) % unsigned(1 + k)) / k;    // 0 to 1
    default: return 0.0;
    }
}

double interiorValue(const FractalParameters& f, double a, double b, double closest) {
    const double k = f.interiorFactor;
    switch (f.interiorType) {
    case 0: return k;
    case 1: return std::sqrt(closest) * k;
    case 2: return a * k;
    case 3: return b * k;
    case 4: return a * a * k;
    case 5: return b * b * k;
    case 6: return a * a + b * b * k;  // sic: POV-Ray scales only b^2
    default: return 0.0;
    }
}

// One step z -> z^n + c for the exponents POV-Ray writes out, the general binomial sum for others.
struct PowerStep {
    int exponent;
    void operator()(double& a, double& b, double a2, double b2, double cr, double ci) const {
        switch (exponent) {
        case 2:
            b = 2.0 * a * b + ci;
            a = a2 - b2 + cr;
            return;
        case 3:
            b = 3.0 * a2 * b - b2 * b + ci;
            a = a2 * a - 3.0 * a * b2 + cr;
            return;
        case 4:
            b = 4.0 * (a2 * a * b - a * b2 * b) + ci;
            a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + cr;
            return;
        default: {
            const int* c = binomialRow(exponent);
            double realPart = std::pow(a, exponent);
            for (int k = 2; k <= exponent; k += 2) realPart += c[k] * std::pow(a, exponent - k) * std::pow(b, k);
            double imaginaryPart = 0.0;
            for (int k = 1; k <= exponent; k += 2) imaginaryPart += c[k] * std::pow(a, exponent - k) * std::pow(b, k);
            a = realPart + cr;
            b = imaginaryPart + ci;
        }
        }
    }
};

// z -> z^n + c from z = start until |z| > 2: the mandel form (c the point) and the julia form
// (c fixed, z the point).
double escapeTime(const FractalParameters& f, double a, double b, double cr, double ci) {
    const PowerStep step{f.exponent};
    double a2 = a * a, b2 = b * b;
    double closest = a2 + b2;
    for (int i = 0; i < f.iterations; ++i) {
        step(a, b, a2, b2, cr, ci);
        a2 = a * a;
        b2 = b * b;
        const double distance = a2 + b2;
        if (distance < closest) closest = distance;
        if (distance > 4.0) return exteriorValue(f, i, a, b);
    }
    return interiorValue(f, a, b, closest);
}

// The magnet formulas: z -> ((z^2 + c - 1) / (2z + c - 2))^2 (type 1) and its cubic companion
// (type 2), until z escapes beyond 100 or settles at 1.
double magnetTime(const FractalParameters& f, double a, double b, double cr, double ci, double closest) {
    double a2 = a * a, b2 = b * b;
    const double c1r = cr - 1, c2r = cr - 2;
    const double c1c2r = c1r * c2r - ci * ci;
    const double c1c2i = (c1r + c2r) * ci;
    for (int i = 0; i < f.iterations; ++i) {
        double nr, ni, dr, di;
        if (f.magnetType == 1) {
            nr = a2 - b2 + cr - 1;
            ni = 2 * a * b + ci;
            dr = 2 * a + cr - 2;
            di = 2 * b + ci;
        } else {
            nr = a2 * a - 3 * a * b2 + 3 * (a * c1r - b * ci) + c1c2r;
            ni = 3 * a2 * b - b2 * b + 3 * (a * ci + b * c1r) + c1c2i;
            dr = 3 * (a2 - b2) + 3 * (a * c2r - b * ci) + c1c2r + 1;
            di = 6 * a * b + 3 * (a * ci + b * c2r) + c1c2i;
        }
        const double d = dr * dr + di * di;
        a = (nr * dr + ni * di) / d;
        b = (ni * dr - nr * di) / d;
        b2 = b * b;
        b = 2 * a * b;
        a = a * a - b2;
        a2 = a * a;
        b2 = b * b;
        const double distance = a2 + b2;
        if (distance < closest) closest = distance;
        const double fromOne = a - 1;
        if (distance > 10000.0 || fromOne * fromOne + b2 < 1 / 10000.0) return exteriorValue(f, i, a, b);
    }
    return interiorValue(f, a, b, closest);
}

}  // namespace

double mandelPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    return escapeTime(pattern.parameters->fractal, p.x, p.y, p.x, p.y);
}

double juliaPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    const glm::dvec2& c = pattern.parameters->fractal.juliaCoordinate;
    return escapeTime(pattern.parameters->fractal, p.x, p.y, c.x, c.y);
}

double magnetPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    const FractalParameters& f = pattern.parameters->fractal;
    if (f.magnetJulia) return magnetTime(f, p.x, p.y, f.juliaCoordinate.x, f.juliaCoordinate.y, p.x * p.x + p.y * p.y);
    return magnetTime(f, 0.0, 0.0, p.x, p.y, 10000.0);
}

}  // namespace povtrace
