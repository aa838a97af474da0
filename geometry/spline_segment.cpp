#include "geometry/spline_segment.h"

#include "geometry/polynomial_solver.h"

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON: points closer than this in both coordinates are the same point.
constexpr double kEpsilon = 1e-10;

bool samePoint(const glm::dvec2& p, const glm::dvec2& q) {
    return std::abs(p.x - q.x) < kEpsilon && std::abs(p.y - q.y) < kEpsilon;
}

// How many points past the first a piece of `kind` reaches.
std::size_t reach(OutlineSpline kind) {
    switch (kind) {
    case OutlineSpline::Linear: return 1;
    case OutlineSpline::Quadratic: return 2;
    default: return 3;
    }
}

}  // namespace

SplineSegment splineSegment(OutlineSpline kind, const glm::dvec2* p, bool backwardBezier) {
    SplineSegment s;
    // The candidates for the bounding rectangle: four values per axis, as POV-Ray keeps them, the
    // piece's ends to begin with.
    double x[4] = {}, y[4] = {};
    auto ends = [&](const glm::dvec2& from, const glm::dvec2& to) {
        x[0] = x[2] = from.x, x[1] = x[3] = to.x;
        y[0] = y[2] = from.y, y[1] = y[3] = to.y;
    };
    // The operations are POV-Ray's, in its order, so that the coefficients agree to the last bit.
    switch (kind) {
    case OutlineSpline::Linear:
        s.c = -1.0 * p[0] + 1.0 * p[1];
        s.d = p[0];
        ends(p[0], p[1]);
        break;
    case OutlineSpline::Quadratic:
        s.b = 0.5 * p[0] - 1.0 * p[1] + 0.5 * p[2];
        s.c = -0.5 * p[0] + 0.5 * p[2];
        s.d = p[1];
        ends(p[1], p[2]);
        break;
    case OutlineSpline::Cubic:
        s.a = -0.5 * p[0] + 1.5 * p[1] - 1.5 * p[2] + 0.5 * p[3];
        s.b = p[0] - 2.5 * p[1] + 2.0 * p[2] - 0.5 * p[3];
        s.c = -0.5 * p[0] + 0.5 * p[2];
        s.d = p[1];
        ends(p[1], p[2]);
        break;
    case OutlineSpline::Bezier:
        if (backwardBezier) {
            s.a = p[0] - 3.0 * p[1] + 3.0 * p[2] - p[3];
            s.b = 3.0 * p[1] - 6.0 * p[2] + 3.0 * p[3];
            s.c = 3.0 * p[2] - 3.0 * p[3];
            s.d = p[3];
        } else {
            s.a = p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0];
            s.b = 3.0 * p[2] - 6.0 * p[1] + 3.0 * p[0];
            s.c = 3.0 * p[1] - 3.0 * p[0];
            s.d = p[0];
        }
        for (int i = 0; i < 4; ++i) x[i] = p[i].x, y[i] = p[i].y;
        break;
    }
    if (kind == OutlineSpline::Quadratic || kind == OutlineSpline::Cubic) {
        // The extremes inside the piece, where the slope along an axis vanishes. POV-Ray writes the
        // extreme found by root k over candidate k, so the ends survive in the other two.
        for (int axis = 0; axis < 2; ++axis) {
            const double slope[3] = {3.0 * s.a[axis], 2.0 * s.b[axis], s.c[axis]};
            PolynomialRoots w;
            double* values = axis == 0 ? x : y;
            for (int n = solvePolynomial(2, slope, false, 0.0, w); n-- > 0;) {
                if (w[n] >= 0.0 && w[n] <= 1.0)
                    values[n] = w[n] * (w[n] * (w[n] * s.a[axis] + s.b[axis]) + s.c[axis]) + s.d[axis];
            }
        }
    }
    s.low = {std::min(std::min(x[0], x[1]), std::min(x[2], x[3])), std::min(std::min(y[0], y[1]), std::min(y[2], y[3]))};
    s.high = {std::max(std::max(x[0], x[1]), std::max(x[2], x[3])), std::max(std::max(y[0], y[1]), std::max(y[2], y[3]))};
    return s;
}

std::size_t latheSegmentCount(const Lathe& lathe) {
    const std::size_t n = lathe.points.size();
    switch (lathe.spline) {
    case OutlineSpline::Linear: return n >= 1 ? n - 1 : 0;
    case OutlineSpline::Quadratic: return n >= 2 ? n - 2 : 0;
    case OutlineSpline::Cubic: return n >= 3 ? n - 3 : 0;
    case OutlineSpline::Bezier: return n / 4;
    }
    return 0;
}

SplineSegment latheSegment(const Lathe& lathe, std::size_t index) {
    const std::size_t first = lathe.spline == OutlineSpline::Bezier ? 4 * index : index;
    return splineSegment(lathe.spline, &lathe.points[first]);
}

PrismOutline::PrismOutline(const Prism& prism)
    : prism_(prism),
      loopStart_(prism.points.empty() ? glm::dvec2(0.0)
                 : prism.spline == OutlineSpline::Linear || prism.points.size() < 2 ? prism.points[0]
                                                                                   : prism.points[1]) {}

bool PrismOutline::next(SplineSegment& segment) {
    const auto& p = prism_.points;
    const OutlineSpline kind = prism_.spline;
    if (ranOut_ || index_ + 1 >= p.size()) return false;
    if (index_ + reach(kind) >= p.size()) {
        ranOut_ = true;
        return false;
    }
    segment = splineSegment(kind, &p[index_], true);
    // A piece that comes back to the loop's first point closes the loop: the next loop starts
    // after the points that only guided this one.
    std::size_t& i = index_;
    switch (kind) {
    case OutlineSpline::Linear:
        if (samePoint(p[i + 1], loopStart_)) {
            ++i;
            if (i + 1 < p.size()) loopStart_ = p[i + 1];
        }
        break;
    case OutlineSpline::Quadratic:
        if (samePoint(p[i + 2], loopStart_)) {
            i += 2;
            if (i + 2 < p.size()) loopStart_ = p[i + 2];
        }
        break;
    case OutlineSpline::Cubic:
        if (samePoint(p[i + 2], loopStart_)) {
            i += 3;
            if (i + 2 < p.size()) loopStart_ = p[i + 2];
        }
        break;
    case OutlineSpline::Bezier: i += 3; break;
    }
    ++i;
    return true;
}

}  // namespace povtrace
