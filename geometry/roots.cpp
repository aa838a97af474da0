#include "geometry/roots.h"

#include <cmath>

namespace povtrace {

namespace {

double evaluate(const std::vector<double>& c, double t) {
    double value = 0;
    for (std::size_t i = c.size(); i-- > 0;) value = value * t + c[i];
    return value;
}

// A root in [a, b] of a polynomial monotonic there, or none where it keeps one sign.
bool rootBetween(const std::vector<double>& c, double a, double b, double& root) {
    double fa = evaluate(c, a), fb = evaluate(c, b);
    if (fa == 0) return root = a, true;
    if (fb == 0) return root = b, true;
    if ((fa < 0) == (fb < 0)) return false;
    for (int i = 0; i < 200 && b - a > 1e-14 * (1 + std::abs(a)); ++i) {
        const double m = 0.5 * (a + b);
        const double fm = evaluate(c, m);
        if (fm == 0) return root = m, true;
        if ((fm < 0) == (fa < 0)) a = m, fa = fm;
        else b = m;
    }
    root = 0.5 * (a + b);
    return true;
}

}  // namespace

std::vector<double> polynomialRoots(const std::vector<double>& coefficients, double low, double high) {
    std::vector<double> c = coefficients;
    // The leading coefficients that vanish lower the degree.
    double scale = 0;
    for (double v : c) scale = std::max(scale, std::abs(v));
    while (c.size() > 1 && std::abs(c.back()) <= 1e-14 * scale) c.pop_back();
    std::vector<double> roots;
    if (c.size() <= 1) return roots;
    if (c.size() == 2) {
        const double t = -c[0] / c[1];
        if (t >= low && t <= high) roots.push_back(t);
        return roots;
    }
    std::vector<double> derivative(c.size() - 1);
    for (std::size_t i = 1; i < c.size(); ++i) derivative[i - 1] = c[i] * double(i);
    std::vector<double> edges{low};
    for (double t : polynomialRoots(derivative, low, high)) edges.push_back(t);
    edges.push_back(high);
    for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
        double root;
        if (rootBetween(c, edges[i], edges[i + 1], root)) {
            if (roots.empty() || root - roots.back() > 1e-12 * (1 + std::abs(root))) roots.push_back(root);
        } else if (i > 0) {
            // A touching root at an extremum: the polynomial comes within rounding of zero there.
            const double t = edges[i];
            const double f = evaluate(c, t);
            if (std::abs(f) <= 1e-12 * scale && (roots.empty() || t - roots.back() > 1e-9)) roots.push_back(t);
        }
    }
    return roots;
}

}  // namespace povtrace
