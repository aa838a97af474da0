#pragma once
// Real roots of polynomials, for the shapes whose surfaces are polynomials along a ray (torus, ...).

#include <vector>

namespace povtrace {

// The real roots of c[0] + c[1] t + ... + c[n] t^n in [low, high], ascending. Each root is isolated
// between the roots of the derivative (where the polynomial is monotonic) and refined by bisection,
// so double roots (grazing rays) are found as long as the polynomial touches zero there numerically.
std::vector<double> polynomialRoots(const std::vector<double>& coefficients, double low, double high);

}  // namespace povtrace
