#pragma once
// The chi-square distribution's upper quantile: the x beyond which a chi-square variable with the
// given degrees of freedom falls with probability `upperTail` (Cephes' chdtri, which POV-Ray's focal
// blur takes its confidence thresholds from).

namespace povtrace {

// P(X > x) for X ~ chi-square(degrees): the regularised upper incomplete gamma Q(degrees/2, x/2).
double chiSquareUpperTail(double degrees, double x);

// The x with chiSquareUpperTail(degrees, x) == upperTail, for upperTail in (0, 1).
double chiSquareUpperQuantile(double degrees, double upperTail);

}  // namespace povtrace
