#include "geometry/polynomial_solver.h"

#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's thresholds, tuned for doubles; the pictures of its quartics depend on them.
constexpr double kSmallEnough = 1e-10;       // a coefficient or discriminant below it counts as zero
constexpr double kRelativeError = 1e-12;     // Sturm bisection and regula falsi stop at this width
constexpr int kMaxIterations = 50;
constexpr double kMaxDistance = 1e7;         // Sturm roots are looked for in [0, this]
constexpr double kDifficultRatio = 1e12;     // coefficients this far apart send a quartic to Sturm
constexpr double kTwoPiOverThree = 2.0943951023931954923084;
constexpr double kFourPiOverThree = 4.1887902047863909846168;

// A polynomial lowest power first, for the Sturm sequence.
struct SturmPolynomial {
    int degree = 0;
    std::array<double, kMaxPolynomialDegree + 1> c{};
};

double evaluate(const SturmPolynomial& p, double x) {
    double value = p.c[p.degree];
    for (int i = p.degree - 1; i >= 0; --i) value = value * x + p.c[i];
    return value;
}

// The remainder of u / v, v's leading coefficient being +-1; its degree, 0 for a constant. Trailing
// coefficients below kSmallEnough are taken as zero.
int remainder(const SturmPolynomial& u, const SturmPolynomial& v, SturmPolynomial& r) {
    r = u;
    const int shift = u.degree - v.degree;
    if (v.c[v.degree] < 0.0) {
        // Dividing by a monic -v, with the quotient's alternate signs folded in.
        for (int k = shift - 1; k >= 0; k -= 2) r.c[k] = -r.c[k];
        for (int k = shift; k >= 0; --k)
            for (int j = v.degree + k - 1; j >= k; --j) r.c[j] = -r.c[j] - r.c[v.degree + k] * v.c[j - k];
    } else {
        for (int k = shift; k >= 0; --k)
            for (int j = v.degree + k - 1; j >= k; --j) r.c[j] -= r.c[v.degree + k] * v.c[j - k];
    }
    int k = v.degree - 1;
    while (k >= 0 && std::abs(r.c[k]) < kSmallEnough) r.c[k--] = 0.0;
    r.degree = k < 0 ? 0 : k;
    return r.degree;
}

// The Sturm sequence of seq[0] into seq[1..]; returns the index of its last member.
int buildSturmSequence(SturmPolynomial* seq) {
    const int n = seq[0].degree;
    seq[1].degree = n - 1;
    const double scale = std::abs(seq[0].c[n] * n);
    for (int i = 1; i <= n; ++i) seq[1].c[i - 1] = seq[0].c[i] * i / scale;
    int last = 2;
    for (; remainder(seq[last - 2], seq[last - 1], seq[last]); ++last) {
        SturmPolynomial& p = seq[last];
        const double f = -std::abs(p.c[p.degree]);
        for (int i = p.degree; i >= 0; --i) p.c[i] /= f;
    }
    seq[last].c[0] = -seq[last].c[0];
    return last;
}

int signChanges(const SturmPolynomial* seq, int last, double x) {
    int changes = 0;
    double previous = evaluate(seq[0], x);
    for (int i = 1; i <= last; ++i) {
        const double value = evaluate(seq[i], x);
        if (previous == 0.0 || previous * value < 0) ++changes;
        previous = value;
    }
    return changes;
}

// Sign changes of the leading coefficients (at +infinity) minus those of the constant ones (at 0):
// how many positive roots there are.
int positiveRootCount(const SturmPolynomial* seq, int last) {
    int atInfinity = 0, atZero = 0;
    double previous = seq[0].c[seq[0].degree];
    for (int i = 1; i <= last; ++i) {
        const double value = seq[i].c[seq[i].degree];
        if (previous == 0.0 || previous * value < 0) ++atInfinity;
        previous = value;
    }
    previous = seq[0].c[0];
    for (int i = 1; i <= last; ++i) {
        const double value = seq[i].c[0];
        if (previous == 0.0 || previous * value < 0) ++atZero;
        previous = value;
    }
    return atZero - atInfinity;
}

// Regula falsi (the Illinois variant: the kept end's value halves when one end stays twice) for the
// single root in [a, b]; false when the ends have the same sign or it takes too long.
bool regulaFalsi(const SturmPolynomial& p, double a, double b, double& root) {
    double fa = evaluate(p, a), fb = evaluate(p, b);
    if (fa * fb > 0.0) return false;
    if (std::abs(fa) < kSmallEnough) return root = a, true;
    if (std::abs(fb) < kSmallEnough) return root = b, true;
    double previous = fa;
    for (int i = 0; i < kMaxIterations; ++i) {
        const double x = (fb * a - fa * b) / (fb - fa);
        const double fx = evaluate(p, x);
        if (std::abs(x) > kRelativeError ? std::abs(fx / x) < kRelativeError : std::abs(fx) < kRelativeError)
            return root = x, true;
        // Which end x replaces: the one whose value has fx's sign.
        const bool replacesA = (fa < 0) == (fx < 0);
        if (replacesA) {
            a = x, fa = fx;
            if (previous * fx > 0) fb /= 2;
        } else {
            b = x, fb = fx;
            if (previous * fx > 0) fa /= 2;
        }
        if (std::abs(b - a) < kRelativeError) return root = x, true;
        previous = fx;
    }
    return false;
}

bool narrowEnough(double low, double high, double mid) {
    return std::abs(mid) > kRelativeError ? std::abs((high - low) / mid) < kRelativeError
                                          : std::abs(high - low) < kRelativeError;
}

// The roots in [low, high], where the sequence has atLow and atHigh sign changes; returns how many.
// As POV-Ray's, an interval that narrows to one point before its roots separate gives that point
// once, and a count the bisection contradicts gives none.
int bisect(const SturmPolynomial* seq, int last, double low, double high, int atLow, int atHigh, double* roots) {
    double mid = low;
    if (atLow - atHigh == 1) {
        if (regulaFalsi(seq[0], low, high, roots[0])) return 1;
        for (int i = 0; i < kMaxIterations; ++i) {
            mid = (low + high) / 2;
            const int atMid = signChanges(seq, last, mid);
            if (atMid < atHigh || atMid > atLow) return 0;
            if (narrowEnough(low, high, mid)) return roots[0] = mid, 1;
            if (atLow == atMid) low = mid;
            else high = mid;
        }
        return roots[0] = mid, 1;
    }
    for (int i = 0; i < kMaxIterations; ++i) {
        mid = (low + high) / 2;
        const int atMid = signChanges(seq, last, mid);
        if (atMid < atHigh || atMid > atLow) return 0;
        if (narrowEnough(low, high, mid)) return roots[0] = mid, 1;
        const int below = atLow - atMid, above = atMid - atHigh;
        if (below != 0 && above != 0) {
            const int n = bisect(seq, last, low, mid, atLow, atMid, roots);
            return n + bisect(seq, last, mid, high, atMid, atHigh, roots + n);
        }
        if (below == 0) low = mid;
        else high = mid;
    }
    return roots[0] = mid, 1;
}

// Whether a quartic's coefficients span more than kDifficultRatio. As in POV-Ray (since version 1)
// the largest is remembered with its sign, so a negative one compares below every later magnitude.
bool difficultCoefficients(int degree, const double* c) {
    double biggest = 0.0;
    for (int i = 0; i <= degree; ++i)
        if (std::abs(c[i]) > biggest) biggest = c[i];
    if (biggest == 0.0) return false;
    for (int i = 0; i <= degree; ++i)
        if (c[i] != 0.0 && std::abs(biggest / c[i]) > kDifficultRatio) return true;
    return false;
}

}  // namespace

int solveQuadraticPov(const double* c, double* roots) {
    const double a = c[0];
    double b = -c[1], k = c[2];
    if (a == 0.0) {
        if (b == 0.0) return 0;
        roots[0] = k / b;
        return 1;
    }
    b /= a;
    k /= a;
    const double d = b * b - 4.0 * k;
    if (d > -kSmallEnough && d < kSmallEnough) {
        roots[0] = 0.5 * b;
        return 1;
    }
    if (d < 0.0) return 0;
    const double s = std::sqrt(d);
    roots[0] = (b + s) / 2.0;
    roots[1] = (b - s) / 2.0;
    return 2;
}

int solveCubicPov(const double* c, double* roots) {
    if (c[0] == 0.0) return solveQuadraticPov(c + 1, roots);
    double a1 = c[1], a2 = c[2], a3 = c[3];
    if (c[0] != 1.0) a1 = c[1] / c[0], a2 = c[2] / c[0], a3 = c[3] / c[0];
    const double a1Squared = a1 * a1;
    const double q = (a1Squared - 3.0 * a2) / 9.0;
    const double r = (a1 * (a1Squared - 4.5 * a2) + 13.5 * a3) / 27.0;
    const double q3 = q * q * q, r2 = r * r;
    const double shift = a1 / 3.0;
    if (q3 - r2 >= 0.0) {
        // Three real roots, by the trigonometric form; |r / sqrt(q3)| may round past 1 (NaN roots).
        const double theta = std::acos(r / std::sqrt(q3)) / 3.0;
        const double scale = -2.0 * std::sqrt(q);
        roots[0] = scale * std::cos(theta) - shift;
        roots[1] = scale * std::cos(theta + kTwoPiOverThree) - shift;
        roots[2] = scale * std::cos(theta + kFourPiOverThree) - shift;
        return 3;
    }
    const double s = std::pow(std::sqrt(r2 - q3) + std::abs(r), 1.0 / 3.0);
    roots[0] = r < 0 ? (s + q / s) - shift : -(s + q / s) - shift;
    return 1;
}

int solveQuarticPov(const double* c, double* roots) {
    double c1 = c[1], c2 = c[2], c3 = c[3], c4 = c[4];
    if (c[0] != 1.0) c1 = c[1] / c[0], c2 = c[2] / c[0], c3 = c[3] / c[0], c4 = c[4] / c[0];
    // Depressed quartic y^4 + p y^2 + q y + r (t = y - c1/4) and its resolvent cubic.
    const double c1Squared = c1 * c1;
    const double p = -0.375 * c1Squared + c2;
    const double q = 0.125 * c1Squared * c1 - 0.5 * c1 * c2 + c3;
    const double r = -0.01171875 * c1Squared * c1Squared + 0.0625 * c1Squared * c2 - 0.25 * c1 * c3 + c4;
    const double resolvent[4] = {1.0, -0.5 * p, -r, 0.5 * r * p - 0.125 * q * q};
    double cubicRoots[3];
    if (solveCubicPov(resolvent, cubicRoots) == 0) return 0;
    const double z = cubicRoots[0];
    // The quartic splits into y^2 -+ d1 y + (z -+ d2).
    double d1 = 2.0 * z - p, d2;
    if (d1 < 0.0) {
        if (d1 <= -kSmallEnough) return 0;
        d1 = 0.0;
    }
    if (d1 < kSmallEnough) {
        d2 = z * z - r;
        if (d2 < 0.0) return 0;
        d2 = std::sqrt(d2);
    } else {
        d1 = std::sqrt(d1);
        d2 = 0.5 * q / d1;
    }
    const double d1Squared = d1 * d1, back = -0.25 * c1;
    int n = 0;
    double d = d1Squared - 4.0 * (z - d2);
    if (d == 0) {
        roots[n++] = -0.5 * d1 - back;
    } else if (d > 0) {
        d = std::sqrt(d);
        roots[n++] = -0.5 * (d1 + d) + back;
        roots[n++] = -0.5 * (d1 - d) + back;
    }
    d = d1Squared - 4.0 * (z + d2);
    if (d == 0) {
        roots[n++] = 0.5 * d1 - back;
    } else if (d > 0) {
        d = std::sqrt(d);
        roots[n++] = 0.5 * (d1 + d) + back;
        roots[n++] = 0.5 * (d1 - d) + back;
    }
    return n;
}

int solveSturm(int degree, const double* c, double* roots) {
    std::array<SturmPolynomial, kMaxPolynomialDegree + 1> seq;
    seq[0].degree = degree;
    for (int i = 0; i <= degree; ++i) seq[0].c[degree - i] = c[i] / c[0];
    const int last = buildSturmSequence(seq.data());
    if (positiveRootCount(seq.data(), last) == 0) return 0;
    const int atLow = signChanges(seq.data(), last, 0.0);
    const int atHigh = signChanges(seq.data(), last, kMaxDistance);
    if (atLow == atHigh) return 0;
    return bisect(seq.data(), last, 0.0, kMaxDistance, atLow, atHigh, roots);
}

int solvePolynomial(int degree, const double* c, bool sturm, double smallRootTolerance, PolynomialRoots& roots) {
    int lead = 0;
    while (std::abs(c[lead]) < kSmallEnough && lead < degree) ++lead;
    const int n = degree - lead;
    c += lead;
    // A root near zero is divided out by dropping the constant term: |c[n] / c[n-1]| estimates it.
    auto dropZeroRoot = [&] {
        return smallRootTolerance > 0.0 && c[n - 1] != 0.0 && std::abs(c[n] / c[n - 1]) < smallRootTolerance;
    };
    switch (n) {
    case 0: return 0;
    case 1:
        if (c[0] == 0.0) return 0;
        roots[0] = -c[1] / c[0];
        return 1;
    case 2: return solveQuadraticPov(c, roots.data());
    case 3:
        if (dropZeroRoot()) return solveQuadraticPov(c, roots.data());
        return sturm ? solveSturm(3, c, roots.data()) : solveCubicPov(c, roots.data());
    case 4:
        if (dropZeroRoot()) return sturm ? solveSturm(3, c, roots.data()) : solveCubicPov(c, roots.data());
        if (sturm || difficultCoefficients(4, c)) return solveSturm(4, c, roots.data());
        return solveQuarticPov(c, roots.data());
    default:
        // POV-Ray works out the divided-out solution here too, and then overwrites it with the full one.
        return solveSturm(n, c, roots.data());
    }
}

}  // namespace povtrace
