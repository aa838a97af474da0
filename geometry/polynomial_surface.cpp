#include "geometry/polynomial_surface.h"

#include "geometry/polynomial_solver.h"
#include "geometry/shape_hits.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's poly tolerances, in the object's space along a unit direction.
constexpr double kDepthTolerance = 1e-4;   // nearer roots are the surface the ray starts on
constexpr double kRootTolerance = 1e-4;    // a root this near zero is divided out before solving
constexpr double kInsideTolerance = 1e-4;  // values below it are inside
constexpr double kCoefficientLimit = 1e-20;  // a quadratic's t^2 (or t) term below it is absent

using Powers = std::array<double, kMaxPolynomialDegree + 1>;

// 1, v, v^2, ... v^order, each from the one before, as POV-Ray builds them.
Powers powersOf(double v, int order) {
    Powers p{};
    p[0] = 1.0;
    if (order >= 1) p[1] = v;
    for (int i = 2; i <= order; ++i) p[i] = v * p[i - 1];
    return p;
}

double binomial(int n, int k) {
    double b = 1.0;
    for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;  // exact: every partial product is an integer
    return b;
}

// Calls visit(i, j, k, coefficient) for each term x^i y^j z^k in the scene's order: falling power of
// x, then of y, then of z.
template <typename Visit>
void forEachTerm(const Polynomial& polynomial, Visit&& visit) {
    const int order = polynomial.order;
    std::size_t term = 0;
    for (int i = order; i >= 0; --i)
        for (int j = order - i; j >= 0; --j)
            for (int k = order - i - j; k >= 0; --k) visit(i, j, k, polynomial.coefficients[term++]);
}

// The coefficients of (o + t d)^n by falling power of t: C(n, h) d^(n-h) o^h at index h.
void binomialExpansion(int n, const Powers& o, const Powers& d, double* out) {
    for (int h = 0; h <= n; ++h) out[h] = binomial(n, h) * d[n - h] * o[h];
}

// A quadric in POV-Ray's own closed form: the poly of order 2 takes this path, not the solver's.
int quadricRoots(const std::vector<double>& a, const glm::dvec3& o, const glm::dvec3& d, PolynomialRoots& roots) {
    const double x = o.x, y = o.y, z = o.z, xx = d.x, yy = d.y, zz = d.z;
    // The squares first, as POV-Ray groups them: the last bits of the roots depend on it.
    const double x2 = x * x, y2 = y * y, z2 = z * z, xx2 = xx * xx, yy2 = yy * yy, zz2 = zz * zz;
    const double ac = a[0] * xx2 + a[1] * xx * yy + a[2] * xx * zz + a[4] * yy2 + a[5] * yy * zz + a[7] * zz2;
    const double bc = 2 * a[0] * x * xx + a[1] * (x * yy + xx * y) + a[2] * (x * zz + xx * z) + a[3] * xx +
                      2 * a[4] * y * yy + a[5] * (y * zz + yy * z) + a[6] * yy + 2 * a[7] * z * zz + a[8] * zz;
    const double cc = a[0] * x2 + a[1] * x * y + a[2] * x * z + a[3] * x + a[4] * y2 + a[5] * y * z + a[6] * y +
                      a[7] * z2 + a[8] * z + a[9];
    if (std::abs(ac) < kCoefficientLimit) {
        if (std::abs(bc) < kCoefficientLimit) return 0;
        roots[0] = -cc / bc;
        return 1;
    }
    double discriminant = bc * bc - 4.0 * ac * cc;
    if (discriminant < 0.0) return 0;
    discriminant = std::sqrt(discriminant);
    roots[0] = (-bc + discriminant) / (2.0 * ac);
    roots[1] = (-bc - discriminant) / (2.0 * ac);
    return 2;
}

}  // namespace

std::vector<double> rayPolynomial(const Polynomial& polynomial, const glm::dvec3& origin, const glm::dvec3& direction) {
    const int order = polynomial.order;
    std::array<Powers, 3> o, d;
    for (int axis = 0; axis < 3; ++axis) o[axis] = powersOf(origin[axis], order), d[axis] = powersOf(direction[axis], order);
    std::vector<double> result(order + 1, 0.0);
    std::array<double, kMaxPolynomialDegree + 1> tx{}, ty{}, tz{};
    int lastI = -1, lastJ = -1;
    forEachTerm(polynomial, [&](int i, int j, int k, double coefficient) {
        // x's and y's expansions serve every term that shares their powers.
        if (i != lastI) binomialExpansion(i, o[0], d[0], tx.data()), lastI = i, lastJ = -1;
        if (j != lastJ) binomialExpansion(j, o[1], d[1], ty.data()), lastJ = j;
        if (coefficient == 0) return;
        binomialExpansion(k, o[2], d[2], tz.data());
        // A term of degree i + j + k contributes from t^(i+j+k) down: index order - (i+j+k) onwards.
        const int offset = order - (i + j + k);
        for (int i1 = 0; i1 <= i; ++i1)
            for (int j1 = 0; j1 <= j; ++j1)
                for (int k1 = 0; k1 <= k; ++k1) result[offset + i1 + j1 + k1] += coefficient * tx[i1] * ty[j1] * tz[k1];
    });
    return result;
}

double polynomialValue(const Polynomial& polynomial, const glm::dvec3& p) {
    const int order = polynomial.order;
    const Powers x = powersOf(p.x, order), y = powersOf(p.y, order), z = powersOf(p.z, order);
    double value = 0.0;
    forEachTerm(polynomial, [&](int i, int j, int k, double c) {
        if (c != 0.0) value += c * x[i] * y[j] * z[k];
    });
    return value;
}

glm::dvec3 polynomialGradient(const Polynomial& polynomial, const glm::dvec3& p) {
    const int order = polynomial.order;
    const Powers x = powersOf(p.x, order), y = powersOf(p.y, order), z = powersOf(p.z, order);
    glm::dvec3 gradient(0.0);
    forEachTerm(polynomial, [&](int i, int j, int k, double c) {
        if (i >= 1) gradient.x += i * c * (x[i - 1] * y[j] * z[k]);
        if (j >= 1) gradient.y += j * c * (x[i] * y[j - 1] * z[k]);
        if (k >= 1) gradient.z += k * c * (x[i] * y[j] * z[k - 1]);
    });
    return gradient;
}

void polynomialHits(const Polynomial& polynomial, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    // POV-Ray solves along a unit direction: its tolerances are lengths in the object's space.
    const double length = glm::length(ray.direction);
    if (length == 0) return;
    const glm::dvec3 direction = ray.direction / length;
    PolynomialRoots roots;
    int count = 0;
    if (polynomial.order == 2) {
        count = quadricRoots(polynomial.coefficients, ray.origin, direction, roots);
    } else {
        const std::vector<double> c = rayPolynomial(polynomial, ray.origin, direction);
        // Exactly vanishing leading terms lower the degree; a line or less has no crossings here.
        std::size_t lead = 0;
        while (lead < c.size() && c[lead] == 0.0) ++lead;
        const int degree = int(c.size()) - 1 - int(lead);
        if (degree > 1) count = solvePolynomial(degree, c.data() + lead, polynomial.sturm, kRootTolerance, roots);
    }
    for (int i = 0; i < count; ++i) {
        const double t = roots[i];
        if (!(t > kDepthTolerance)) continue;  // NaN roots go too
        bool repeated = false;
        for (int j = 0; j < i && !repeated; ++j) repeated = roots[j] == t;
        if (repeated) continue;
        const double distance = t / length;
        if (distance > lo && distance < hi)
            hits.push_back({distance, polynomialGradient(polynomial, ray.origin + t * direction)});
    }
}

bool polynomialInside(const Polynomial& polynomial, const glm::dvec3& p) {
    return polynomialValue(polynomial, p) < kInsideTolerance;
}

}  // namespace povtrace
