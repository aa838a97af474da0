#pragma once
// The real roots of a polynomial along a ray, found the way POV-Ray 3.7 finds them for its algebraic
// surfaces (poly, cubic, quartic): closed forms for degrees 2 to 4 (the quartic by Vieta's resolvent
// cubic), Sturm sequences with regula falsi and bisection otherwise or when asked for. The pictures
// depend on the exact roots, their misses and their spurious ones, so each step keeps POV-Ray's
// thresholds. geometry/roots.h is our own general solver (the torus uses it).

#include <array>

namespace povtrace {

// The most roots (and the highest degree) the solver takes: POV-Ray's MAX_ORDER.
constexpr int kMaxPolynomialDegree = 35;

using PolynomialRoots = std::array<double, kMaxPolynomialDegree>;

// Roots of c[0] t^n + c[1] t^(n-1) + ... + c[n] (highest power first), in no particular order,
// into `roots`; returns how many. Leading coefficients below 1e-10 are dropped first. `sturm` asks
// for Sturm sequences at degrees 3 and 4 (above 4 they are always used, and they only find roots in
// [0, 1e7]). With `smallRootTolerance` > 0 a root within about that of zero (|c[n] / c[n-1]| below
// it) is divided out at degrees 3 and 4, as POV-Ray does against surface acne; some roots may be
// NaN, where the closed forms meet rounding, and callers drop them with the roots too close by.
int solvePolynomial(int degree, const double* c, bool sturm, double smallRootTolerance, PolynomialRoots& roots);

// The closed forms on their own, highest power first, as POV-Ray's: a quadratic with a near-zero
// discriminant (|d| < 1e-10 after dividing by the leading coefficient) has one root.
int solveQuadraticPov(const double* c, double* roots);
int solveCubicPov(const double* c, double* roots);
int solveQuarticPov(const double* c, double* roots);

// The roots in [0, 1e7] by a Sturm sequence.
int solveSturm(int degree, const double* c, double* roots);

}  // namespace povtrace
