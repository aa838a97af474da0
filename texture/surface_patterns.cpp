// Patterns of the surface's orientation, which need the intersection and not only the point: slope
// (the normal's angle to a direction, optionally mixed with the height along another) and aoi (the
// angle between the normal and the ray), as POV-Ray 3.7 computes them. Without a surface both are 0.

#include "texture/pattern_functions.h"

#include <cmath>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

double length(const glm::dvec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
// POV-Ray normalises by multiplying with the reciprocal length.
glm::dvec3 normalized(const glm::dvec3& v) { return v * (1.0 / length(v)); }
double dot(const glm::dvec3& a, const glm::dvec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// What POV-Ray's parser makes of `slope { V, LOW, HIGH altitude A, LOW, HIGH }`: unit directions,
// their shares of the value (adding up to 1), the ranges as offset and width, and whether a
// direction is a plain (possibly negated) axis.
struct SlopeSetup {
    glm::dvec3 slope{0.0}, altitude{0.0};
    double slopeShare = 1.0, altitudeShare = 0.0;
    double slopeLow = 0.0, slopeWidth = 0.0, altitudeLow = 0.0, altitudeWidth = 0.0;
    int slopeAxis = 0, altitudeAxis = 0;  // +-(1 + axis) for an axis, 0 otherwise
};

// A range given as low and high: offset and width, none when high is 0 or equals low.
void range(const glm::dvec2& lowHigh, double& low, double& width) {
    low = lowHigh[0];
    width = lowHigh[1];
    if (width != 0.0 && width == low) low = width = 0.0;
    else width -= low;
}

int axisOf(const glm::dvec3& v) {
    for (int i = 0; i < 3; ++i) {
        if (v[i] == 1.0) return i + 1;
        if (v[i] == -1.0) return -(i + 1);
    }
    return 0;
}

SlopeSetup setUp(const SlopeParameters& s) {
    SlopeSetup setup;
    range(s.slopeRange, setup.slopeLow, setup.slopeWidth);
    range(s.altitudeRange, setup.altitudeLow, setup.altitudeWidth);
    setup.slope = s.slope;
    if (s.pointAt) return setup;
    setup.altitude = s.altitude;
    const double slopeLength = length(s.slope), altitudeLength = length(s.altitude);
    if (slopeLength != 0.0) setup.slope = normalized(s.slope);
    if (altitudeLength != 0.0) setup.altitude = normalized(s.altitude);
    setup.slopeShare = slopeLength / (slopeLength + altitudeLength);
    setup.altitudeShare = 1.0 - setup.slopeShare;
    setup.slopeAxis = axisOf(setup.slope);
    setup.altitudeAxis = axisOf(setup.altitude);
    return setup;
}

// The component of v along a direction, taken directly for an axis.
double along(const glm::dvec3& v, const glm::dvec3& direction, int axis) {
    if (axis > 0) return v[axis - 1];
    if (axis < 0) return -v[-axis - 1];
    return dot(v, direction);
}

// Into [0, 1): wrapped, except that exactly 1 stays just below it rather than starting over.
double wrapped(double value, bool nearOne) {
    if (nearOne) return value - kEpsilon;
    return value < 0.0 ? 1.0 + std::fmod(value, 1.0) : std::fmod(value, 1.0);
}

}  // namespace

double slopePattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    if (!lookup.surface) return 0.0;
    const SurfacePoint& surface = *lookup.surface;
    const SlopeParameters& parameters = pattern.parameters->slope;
    const SlopeSetup s = setUp(parameters);
    double cosine;
    if (parameters.pointAt) {
        const glm::dvec3 toward = s.slope - surface.point;
        cosine = dot(surface.normal, normalized(toward));
    } else {
        cosine = along(surface.normal, s.slope, s.slopeAxis);
    }
    cosine = std::fmin(std::fmax(cosine, -1.0), 1.0);
    // The normal's angle above the plane across the direction, from -90 to 90 degrees, as 0 to 1.
    double value = std::asin(cosine) / M_PI * 2;
    value = (value + 1.0) * 0.5;
    if (0.0 != s.slopeWidth) value = (value - s.slopeLow) / s.slopeWidth;
    if (s.altitudeShare == 0.0) return wrapped(value, value == 1.0);

    double height = along(p, s.altitude, s.altitudeAxis);
    if (0.0 != s.altitudeWidth) height = (height - s.altitudeLow) / s.altitudeWidth;
    const double mixed = s.slopeShare * value + s.altitudeShare * height;
    return wrapped(mixed, mixed - 1.0 < kEpsilon && mixed >= 1.0);
}

double aoiPattern(const Pattern&, const glm::dvec3&, const PatternLookup& lookup) {
    if (!lookup.surface) return 0.0;
    const glm::dvec3& n = lookup.surface->normal;
    const glm::dvec3& d = lookup.surface->rayDirection;
    const double cosine = dot(normalized(n), normalized(d));
    return std::acos(std::fmin(std::fmax(cosine, -1.0), 1.0)) / M_PI;
}

}  // namespace povtrace
