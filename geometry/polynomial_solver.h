#pragma once
// Real roots of a polynomial the way POV-Ray 3.7 finds them for its spline shapes (lathe, sor,
// prism): closed forms up to the quartic, Sturm sequences beyond, with POV-Ray's tolerances. The
// shapes need its exact behaviour near tangents (which roots survive, which vanish), not merely
// correct roots, so this is kept apart from roots.h.

namespace povtrace {

// The highest degree solvePolynomial takes (POV-Ray's MAX_ORDER).
inline constexpr int kMaxSolverDegree = 35;

// The real roots of c[0] x^n + c[1] x^(n-1) + ... + c[n] (highest power first), written to `roots`
// (room for n) in no particular order; returns how many.
// - Leading coefficients smaller than 1e-10 in size are dropped, lowering the degree.
// - A quadratic whose discriminant is within 1e-10 of zero has one (double) root.
// - Degree 5 and up, cubics and quartics when `sturm` is set, and quartics whose coefficients
//   span more than 12 orders of magnitude go to the Sturm solver, which finds only the roots in
//   (0, 1e7].
int solvePolynomial(int degree, const double* coefficients, double* roots, bool sturm);

}  // namespace povtrace
