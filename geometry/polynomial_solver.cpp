#include "geometry/polynomial_solver.h"

#include <array>
#include <cmath>

namespace povtrace {

namespace {

// Below this a coefficient (or a discriminant, or a Sturm remainder's coefficient) counts as zero.
constexpr double kSmallEnough = 1e-10;
// The relative width at which a root is taken as found.
constexpr double kRelativeError = 1e-12;
constexpr int kMaxIterations = 50;
// The Sturm solver looks for roots between 0 and this (POV-Ray's MAX_DISTANCE).
constexpr double kSturmReach = 1e7;
// Quartic coefficients spanning more than this ratio are left to the Sturm solver.
constexpr double kDifficultSpan = 1e12;

constexpr double kTwoPiOverThree = 2.0943951023931954923084;
constexpr double kFourPiOverThree = 4.1887902047863909846168;

// Coefficients lowest power first: c[i] multiplies x^i. Only c[0..degree] are ever set or read.
struct Polynomial {
    int degree;
    std::array<double, kMaxSolverDegree + 1> c;
};

double evaluate(const Polynomial& p, double x) {
    double value = p.c[p.degree];
    for (int i = p.degree - 1; i >= 0; --i) value = value * x + p.c[i];
    return value;
}

// The remainder of u / v into r, for v whose leading coefficient is +1 or -1; returns r's degree
// (0 for a constant). Remainder coefficients below kSmallEnough are cleared from the top down.
int remainder(const Polynomial& u, const Polynomial& v, Polynomial& r) {
    r.degree = u.degree;
    for (int i = 0; i <= u.degree; ++i) r.c[i] = u.c[i];
    const int span = u.degree - v.degree;
    if (v.c[v.degree] < 0.0) {
        // Dividing by -v: the quotient's alternate terms change sign, and each step negates.
        for (int k = span - 1; k >= 0; k -= 2) r.c[k] = -r.c[k];
        for (int k = span; k >= 0; --k)
            for (int j = v.degree + k - 1; j >= k; --j) r.c[j] = -r.c[j] - r.c[v.degree + k] * v.c[j - k];
    } else {
        for (int k = span; k >= 0; --k)
            for (int j = v.degree + k - 1; j >= k; --j) r.c[j] -= r.c[v.degree + k] * v.c[j - k];
    }
    int k = v.degree - 1;
    while (k >= 0 && std::abs(r.c[k]) < kSmallEnough) r.c[k--] = 0.0;
    r.degree = k < 0 ? 0 : k;
    return r.degree;
}

// The Sturm sequence of sequence[0] (monic): its derivative, then the negated remainders, each
// scaled to a leading coefficient of magnitude one. Returns the index of the last member.
int buildSturmSequence(Polynomial* sequence) {
    const int degree = sequence[0].degree;
    const double scale = std::abs(sequence[0].c[degree] * degree);
    sequence[1].degree = degree - 1;
    for (int i = 1; i <= degree; ++i) sequence[1].c[i - 1] = sequence[0].c[i] * i / scale;
    Polynomial* member = sequence + 2;
    for (; remainder(member[-2], member[-1], *member) != 0; ++member) {
        const double lead = -std::abs(member->c[member->degree]);
        for (int i = member->degree; i >= 0; --i) member->c[i] /= lead;
    }
    member->c[0] = -member->c[0];
    return int(member - sequence);
}

// Sign changes along the sequence of the given values; a zero counts as a change.
template <typename ValueOf>
int signChanges(int last, ValueOf valueOf) {
    int changes = 0;
    double previous = valueOf(0);
    for (int i = 1; i <= last; ++i) {
        const double value = valueOf(i);
        if (previous == 0.0 || previous * value < 0) ++changes;
        previous = value;
    }
    return changes;
}

int changesAt(const Polynomial* sequence, int last, double x) {
    return signChanges(last, [&](int i) { return evaluate(sequence[i], x); });
}

// Regula falsi with the Illinois halving on [a, b]; false when it does not settle.
bool regulaFalsi(const Polynomial& p, double a, double b, double& root) {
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
        // Replace the end on fx's side; when fx keeps the sign of the last step, halve the other
        // end's value so that the secant does not stall against it.
        const bool sameSideAsLast = previous * fx > 0;
        if ((fa < 0) == (fx < 0)) {
            a = x, fa = fx;
            if (sameSideAsLast) fb /= 2;
        } else {
            b = x, fb = fx;
            if (sameSideAsLast) fa /= 2;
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

// The roots in [low, high], where the sequence has atLow and atHigh sign changes: bisection on
// the count isolates each root, regula falsi (or more bisection) refines it.
int bisectRoots(const Polynomial* sequence, int last, double low, double high, int atLow, int atHigh, double* roots) {
    if (atLow - atHigh == 1) {
        if (regulaFalsi(sequence[0], low, high, roots[0])) return 1;
        double mid = low;
        for (int i = 0; i < kMaxIterations; ++i) {
            mid = 0.5 * (low + high);
            const int atMid = changesAt(sequence, last, mid);
            if (atMid < atHigh || atMid > atLow) return 0;  // rounding broke the count
            if (narrowEnough(low, high, mid)) break;
            if (atLow == atMid) low = mid;
            else high = mid;
        }
        roots[0] = mid;
        return 1;
    }
    double mid = low;
    for (int i = 0; i < kMaxIterations; ++i) {
        mid = 0.5 * (low + high);
        const int atMid = changesAt(sequence, last, mid);
        if (atMid < atHigh || atMid > atLow) return 0;
        if (narrowEnough(low, high, mid)) break;  // several roots too close to tell apart: one
        const int below = atLow - atMid, above = atMid - atHigh;
        if (below != 0 && above != 0) {
            const int found = bisectRoots(sequence, last, low, mid, atLow, atMid, roots);
            return found + bisectRoots(sequence, last, mid, high, atMid, atHigh, roots + found);
        }
        if (below == 0) low = mid;
        else high = mid;
    }
    roots[0] = mid;
    return 1;
}

int sturmRoots(int degree, const double* c, double* roots) {
    std::array<Polynomial, kMaxSolverDegree + 1> sequence;
    sequence[0].degree = degree;
    for (int i = 0; i <= degree; ++i) sequence[0].c[degree - i] = c[i] / c[0];
    const int last = buildSturmSequence(sequence.data());
    // No root on the positive axis at all: sign changes at zero and at infinity agree.
    const int atZero = signChanges(last, [&](int i) { return sequence[i].c[0]; });
    const int atInfinity = signChanges(last, [&](int i) { return sequence[i].c[sequence[i].degree]; });
    if (atZero == atInfinity) return 0;
    const int atLow = changesAt(sequence.data(), last, 0.0);
    const int atHigh = changesAt(sequence.data(), last, kSturmReach);
    if (atLow == atHigh) return 0;
    return bisectRoots(sequence.data(), last, 0.0, kSturmReach, atLow, atHigh, roots);
}

int quadraticRoots(const double* x, double* y) {
    double a = x[0], b = -x[1], c = x[2];
    if (a == 0.0) {
        if (b == 0.0) return 0;
        y[0] = c / b;
        return 1;
    }
    b /= a;
    c /= a;
    const double d = b * b - 4.0 * c;
    if (d > -kSmallEnough && d < kSmallEnough) {
        y[0] = 0.5 * b;
        return 1;
    }
    if (d < 0.0) return 0;
    const double s = std::sqrt(d);
    y[0] = 0.5 * (b + s);
    y[1] = 0.5 * (b - s);
    return 2;
}

// Cardano's, in its trigonometric form when there are three real roots.
int cubicRoots(const double* x, double* y) {
    const double a0 = x[0];
    if (a0 == 0.0) return quadraticRoots(x + 1, y);
    double a1 = x[1], a2 = x[2], a3 = x[3];
    if (a0 != 1.0) a1 /= a0, a2 /= a0, a3 /= a0;
    const double a1Squared = a1 * a1;
    const double q = (a1Squared - 3.0 * a2) / 9.0;
    const double r = (a1 * (a1Squared - 4.5 * a2) + 13.5 * a3) / 27.0;
    const double q3 = q * q * q, r2 = r * r;
    const double shift = a1 / 3.0;
    if (q3 - r2 >= 0.0) {
        const double theta = std::acos(r / std::sqrt(q3)) / 3.0;
        const double scale = -2.0 * std::sqrt(q);
        y[0] = scale * std::cos(theta) - shift;
        y[1] = scale * std::cos(theta + kTwoPiOverThree) - shift;
        y[2] = scale * std::cos(theta + kFourPiOverThree) - shift;
        return 3;
    }
    const double s = std::pow(std::sqrt(r2 - q3) + std::abs(r), 1.0 / 3.0);
    y[0] = (r < 0 ? 1.0 : -1.0) * (s + q / s) - shift;
    return 1;
}

// Whether the quartic's coefficients span too many orders of magnitude for the closed form. The
// largest is taken with its sign, as POV-Ray does: after a negative one, any later coefficient
// replaces it, so this judges by the last of those rather than the largest.
bool difficultQuartic(const double* x) {
    double biggest = 0.0;
    for (int i = 0; i <= 4; ++i)
        if (std::abs(x[i]) > biggest) biggest = x[i];
    if (biggest == 0.0) return false;
    for (int i = 0; i <= 4; ++i)
        if (x[i] != 0.0 && std::abs(biggest / x[i]) > kDifficultSpan) return true;
    return false;
}

// Vieta's (Descartes') method: the depressed quartic split into two quadratics through a root of
// its resolvent cubic.
int quarticRoots(const double* x, double* results) {
    double c1 = x[1], c2 = x[2], c3 = x[3], c4 = x[4];
    if (x[0] != 1.0) c1 /= x[0], c2 /= x[0], c3 /= x[0], c4 /= x[0];
    const double c12 = c1 * c1;
    const double p = -0.375 * c12 + c2;
    const double q = 0.125 * c12 * c1 - 0.5 * c1 * c2 + c3;
    const double r = -0.01171875 * c12 * c12 + 0.0625 * c12 * c2 - 0.25 * c1 * c3 + c4;
    const double resolvent[4] = {1.0, -0.5 * p, -r, 0.5 * r * p - 0.125 * q * q};
    double cubic[3];
    if (cubicRoots(resolvent, cubic) == 0) return 0;
    const double z = cubic[0];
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
    const double d1Squared = d1 * d1, shift = -0.25 * c1;
    int n = 0;
    for (const double side : {-1.0, 1.0}) {
        const double discriminant = d1Squared - 4.0 * (z + side * d2);
        if (discriminant == 0) {
            results[n++] = side * 0.5 * d1 - shift;
        } else if (discriminant > 0) {
            const double s = std::sqrt(discriminant);
            results[n++] = side * 0.5 * (d1 + s) + shift;
            results[n++] = side * 0.5 * (d1 - s) + shift;
        }
    }
    return n;
}

}  // namespace

int solvePolynomial(int degree, const double* coefficients, double* roots, bool sturm) {
    int skip = 0;
    while (skip < degree && std::abs(coefficients[skip]) < kSmallEnough) ++skip;
    const double* c = coefficients + skip;
    switch (degree - skip) {
    case 0: return 0;
    case 1:
        if (c[0] == 0.0) return 0;
        roots[0] = -c[1] / c[0];
        return 1;
    case 2: return quadraticRoots(c, roots);
    case 3: return sturm ? sturmRoots(3, c, roots) : cubicRoots(c, roots);
    case 4: return sturm || difficultQuartic(c) ? sturmRoots(4, c, roots) : quarticRoots(c, roots);
    default: return sturmRoots(degree - skip, c, roots);
    }
}

}  // namespace povtrace
