#include "scene/spline.h"

namespace povtrace {

namespace {

using Entries = std::vector<Spline::Entry>;

double linear(const Entries& e, std::size_t i, int k, double t) {
    const double t1 = e[i].key, t2 = e[i + 1].key;
    const double v1 = e[i].value[k], v2 = e[i + 1].value[k];
    return (t - t1) * (v2 - v1) / (t2 - t1) + v1;
}

// The parabola through keys i-1, i and i+1, in POV-Ray's form and order of operations.
double quadratic(const Entries& e, std::size_t i, int k, double t) {
    const double p1 = e[i - 1].key, p2 = e[i].key, p3 = e[i + 1].key;
    const double v1 = e[i - 1].value[k], v2 = e[i].value[k], v3 = e[i + 1].value[k];
    const double n = (p2 - p1) * (p3 - p1) * (p3 - p2);
    const double a = (-p2 * v1 + p3 * v1 + p1 * v2 - p3 * v2 - p1 * v3 + p2 * v3) / n;
    const double b = (p2 * p2 * v1 - p3 * p3 * v1 - p1 * p1 * v2 + p3 * p3 * v2 + p1 * p1 * v3 - p2 * p2 * v3) / n;
    const double c = (-p2 * p2 * p3 * v1 + p2 * p3 * p3 * v1 + p1 * p1 * p3 * v2 - p1 * p3 * p3 * v2 -
                      p1 * p1 * p2 * v3 + p1 * p2 * p2 * v3) / n;
    return (a * t + b) * t + c;
}

double natural(const Entries& e, std::size_t i, int k, double t) {
    const double h = e[i + 1].key - e[i].key;
    const double c0 = e[i].naturalCoefficient[k], c1 = e[i + 1].naturalCoefficient[k];
    const double d = t - e[i].key;
    double s = c0 / 2.0 + (d * (c1 - c0)) / (6.0 * h);
    s = -(h / 6.0) * (c1 + 2.0 * c0) + (e[i + 1].value[k] - e[i].value[k]) / h + d * s;
    return e[i].value[k] + d * s;
}

// Catmull-Rom between keys i and i+1, with tangents from keys i-1 and i+2.
double catmullRom(const Entries& e, std::size_t i, int k, double t) {
    const double dt = e[i + 1].key - e[i].key;
    const double u = (t - e[i].key) / dt;
    const double slope = (e[i + 1].value[k] - e[i].value[k]) / (e[i + 1].key - e[i].key);
    const double dp0 = ((e[i].value[k] - e[i - 1].value[k]) / (e[i].key - e[i - 1].key) + slope) / 2.0 * dt;
    const double dp1 = ((e[i + 2].value[k] - e[i + 1].value[k]) / (e[i + 2].key - e[i + 1].key) + slope) / 2.0 * dt;
    return e[i].value[k] * (2 * u * u * u - 3 * u * u + 1) + e[i + 1].value[k] * (3 * u * u - 2 * u * u * u) +
           dp0 * (u * u * u - 2 * u * u + u) + dp1 * (u * u * u - u * u);
}

}  // namespace

std::size_t Spline::segmentEnd(double t) const {
    const std::size_t n = entries_.size();
    if (n == 0 || t <= entries_[0].key) return 0;
    if (t >= entries_[n - 1].key) return n;
    // POV-Ray's bisection: the first key above t.
    std::size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (t > entries_[mid].key) lo = mid;
        else hi = mid;
    }
    return hi;
}

void Spline::insert(double key, const Value& value) {
    const std::size_t i = segmentEnd(key);
    const std::size_t n = entries_.size();
    // segmentEnd gives n at and after the last key, so a repeat of the last key is found just before it.
    if (n != 0 && i < n && entries_[i].key == key) {
        entries_[i].value = value;
    } else if (n != 0 && i == n && entries_[n - 1].key == key) {
        entries_[n - 1].value = value;
    } else {
        Entry entry;
        entry.key = key;
        entry.value = value;
        entries_.insert(entries_.begin() + std::ptrdiff_t(i), entry);
    }
}

void Spline::prepare() {
    const std::size_t n = entries_.size();
    for (Entry& e : entries_) e.naturalCoefficient = {};
    if (n < 3) return;  // the end coefficients are zero; with two keys there are no others
    std::vector<double> h(n), b(n), u(n), v(n);
    for (int k = 0; k < 5; ++k) {
        for (std::size_t i = 0; i + 1 < n; ++i) {
            h[i] = entries_[i + 1].key - entries_[i].key;
            b[i] = (entries_[i + 1].value[k] - entries_[i].value[k]) / h[i];
        }
        u[1] = 2 * (h[0] + h[1]);
        v[1] = 6 * (b[1] - b[0]);
        for (std::size_t i = 2; i + 1 < n; ++i) {
            u[i] = 2 * (h[i] + h[i - 1]) - (h[i - 1] * h[i - 1]) / u[i - 1];
            v[i] = 6 * (b[i] - b[i - 1]) - (h[i - 1] * v[i - 1]) / u[i - 1];
        }
        for (std::size_t i = n - 2; i > 0; --i)
            entries_[i].naturalCoefficient[k] = (v[i] - h[i] * entries_[i + 1].naturalCoefficient[k]) / u[i];
    }
}

Spline::Value Spline::evaluate(double t, SplineKind as) const {
    Value v{};
    if (entries_.empty()) return v;
    const std::size_t last = entries_.size() - 1;
    if (last == 0) return entries_[0].value;
    const std::size_t i = segmentEnd(t);
    const Entries& e = entries_;
    for (int k = 0; k < 5; ++k) {
        double& out = v[std::size_t(k)];
        if (as == SplineKind::Cubic) {
            if (last == 1) out = (e[0].value[k] + e[1].value[k]) / 2.0;
            else if (i < 2) out = e[1].value[k];
            else if (i >= last) out = e[last - 1].value[k];
            else out = catmullRom(e, i - 1, k, t);
            continue;
        }
        if (i == 0) { out = e[0].value[k]; continue; }
        if (i > last) { out = e[last].value[k]; continue; }
        switch (as) {
        case SplineKind::Linear: out = linear(e, i - 1, k, t); break;
        case SplineKind::Quadratic:
            if (last == 1) out = linear(e, i - 1, k, t);
            else out = quadratic(e, i > 1 ? i - 1 : i, k, t);
            break;
        case SplineKind::Natural: out = natural(e, i - 1, k, t); break;
        case SplineKind::Cubic: break;
        }
    }
    return v;
}

}  // namespace povtrace
