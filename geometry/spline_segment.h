#pragma once
// The pieces of a lathe's or a prism's outline, as POV-Ray 3.7 builds them from the scene's points:
// each piece a cubic polynomial in a parameter w from 0 to 1, in the outline's plane.
//
// How the points make pieces (n points):
//   linear_spline     n - 1 pieces, point i to point i + 1
//   quadratic_spline  n - 2 pieces, point i + 1 to i + 2, with point i fixing the slope at the start
//   cubic_spline      n - 3 pieces, point i + 1 to i + 2 (Catmull-Rom), points i and i + 3 guiding
//   bezier_spline     n / 4 pieces, each from four points of its own
// A prism walks its points loop by loop (PrismOutline) and runs its Bezier pieces backwards.

#include "scene/shape.h"

#include <glm/vec2.hpp>

#include <cstddef>

namespace povtrace {

struct SplineSegment {
    // p(w) = ((a w + b) w + c) w + d
    glm::dvec2 a{0.0}, b{0.0}, c{0.0}, d{0.0};
    // The rectangle POV-Ray bounds the piece by: its ends and its extremes (its control points for
    // a Bezier piece).
    glm::dvec2 low{0.0}, high{0.0};

    glm::dvec2 at(double w) const { return ((a * w + b) * w + c) * w + d; }
    glm::dvec2 slope(double w) const { return w * (3.0 * a * w + 2.0 * b) + c; }
};

// The piece of `kind` whose points start at `points`; `backwardBezier` runs a Bezier piece from
// its last point (w = 0) to its first (w = 1), as a prism's are.
SplineSegment splineSegment(OutlineSpline kind, const glm::dvec2* points, bool backwardBezier = false);

// A lathe's pieces: how many, and the i-th.
std::size_t latheSegmentCount(const Lathe& lathe);
SplineSegment latheSegment(const Lathe& lathe, std::size_t index);

// A prism's pieces in POV-Ray's order. Each loop of the outline ends on the point it began with
// (the first point, or the second for quadratic and cubic splines); the points that close it are
// passed over, and the next loop begins after them.
class PrismOutline {
public:
    explicit PrismOutline(const Prism& prism);
    // The next piece; false after the last, or where the points run out in the middle of a piece
    // (POV-Ray's "Too few points in prism", which the parser reports).
    bool next(SplineSegment& segment);
    // Whether next() stopped for want of points rather than at the end.
    bool ranOut() const { return ranOut_; }

private:
    const Prism& prism_;
    std::size_t index_ = 0;
    glm::dvec2 loopStart_;
    bool ranOut_ = false;
};

}  // namespace povtrace
