#include "render/chi_square.h"

#include <cmath>
#include <limits>

namespace povtrace {

namespace {

// Q(a, x), the regularised upper incomplete gamma function: by its power series below a + 1, by
// its continued fraction (modified Lentz) above, each where it converges fast.
double upperIncompleteGamma(double a, double x) {
    if (x <= 0.0) return 1.0;
    const double logPrefix = a * std::log(x) - x - std::lgamma(a);
    if (x < a + 1.0) {
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < 1000 && std::fabs(term) > std::fabs(sum) * 1e-17; ++n) {
            term *= x / (a + n);
            sum += term;
        }
        return 1.0 - sum * std::exp(logPrefix);
    }
    constexpr double kTiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, fraction = d;
    for (int n = 1; n < 1000; ++n) {
        const double an = -n * (n - a);
        b += 2.0;
        d = an * d + b;
        if (std::fabs(d) < kTiny) d = kTiny;
        c = b + an / c;
        if (std::fabs(c) < kTiny) c = kTiny;
        d = 1.0 / d;
        const double step = d * c;
        fraction *= step;
        if (std::fabs(step - 1.0) < 1e-17) break;
    }
    return std::exp(logPrefix) * fraction;
}

}  // namespace

double chiSquareUpperTail(double degrees, double x) { return upperIncompleteGamma(0.5 * degrees, 0.5 * x); }

double chiSquareUpperQuantile(double degrees, double upperTail) {
    // The tail falls as x grows: widen until it is below the target, then halve the bracket down
    // to the last bit.
    double low = 0.0, high = degrees + 1.0;
    while (chiSquareUpperTail(degrees, high) > upperTail) high *= 2.0;
    for (int i = 0; i < 200; ++i) {
        const double middle = 0.5 * (low + high);
        if (middle <= low || middle >= high) break;
        (chiSquareUpperTail(degrees, middle) > upperTail ? low : high) = middle;
    }
    return 0.5 * (low + high);
}

}  // namespace povtrace
