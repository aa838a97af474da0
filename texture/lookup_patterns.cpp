// Patterns that look something else up: a user function, another pigment's brightness, a picture's
// brightness and whether the point is inside an object, as POV-Ray 3.7 computes them.

#include "geometry/intersect.h"
#include "scene/function.h"
#include "scene/pigment.h"
#include "scene/scene.h"
#include "texture/image_lookup.h"
#include "texture/pattern_functions.h"
#include "texture/pigment_color.h"

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's grey of a colour: its luminance by the NTSC weights, to POV-Ray's digits.
double grey(const Color& c) { return c.rgb.r * 0.297 + c.rgb.g * 0.589 + c.rgb.b * 0.114; }

// Catmull-Rom interpolation between b (t = 0) and c (t = 1). POV-Ray keeps the coefficients in
// single precision, each computed in double first, and evaluates the cubic in single precision.
float cubic(float t, float a, float b, float c, float d) {
    const float slopeB = float((c - a) * 0.5), slopeC = float((d - b) * 0.5);
    const float e = float(2.0 * (b - c) + slopeB + slopeC);
    const float f = float(-3.0 * (b - c) - 2.0 * slopeB - slopeC);
    return ((e * t + f) * t + slopeB) * t + b;
}

// POV-Ray's wrap of a neighbour's index into the grid. The index is unsigned, so the one before 0
// wraps through the largest size_t rather than to the grid's end, as in POV-Ray.
std::size_t wrapIndex(std::size_t i, std::size_t size) { return i % size; }

struct DensityLookup {
    const DensityGrid& grid;
    std::size_t sx, sy, sz;
    double at(std::size_t x, std::size_t y, std::size_t z) const {
        return double(grid.values[z * sy * sx + y * sx + x]) / grid.maximum;
    }
};

double nearestDensity(const DensityLookup& d, const glm::dvec3& p) {
    const std::size_t x = std::size_t(p.x * double(d.sx)), y = std::size_t(p.y * double(d.sy)), z = std::size_t(p.z * double(d.sz));
    if (x >= d.sx || y >= d.sy || z >= d.sz) return 0.0;
    return d.at(x, y, z);
}

double trilinearDensity(const DensityLookup& d, const glm::dvec3& p) {
    double xx = p.x * double(d.sx), yy = p.y * double(d.sy), zz = p.z * double(d.sz);
    const std::size_t x1 = std::size_t(xx), y1 = std::size_t(yy), z1 = std::size_t(zz);
    const std::size_t x2 = (x1 + 1) % d.sx, y2 = (y1 + 1) % d.sy, z2 = (z1 + 1) % d.sz;
    xx -= std::floor(xx);
    yy -= std::floor(yy);
    zz -= std::floor(zz);
    const double xi = 1.0 - xx, yi = 1.0 - yy;
    const double near = (d.at(x1, y1, z1) * xi + d.at(x2, y1, z1) * xx) * yi + (d.at(x1, y2, z1) * xi + d.at(x2, y2, z1) * xx) * yy;
    const double far = (d.at(x1, y1, z2) * xi + d.at(x2, y1, z2) * xx) * yi + (d.at(x1, y2, z2) * xi + d.at(x2, y2, z2) * xx) * yy;
    return near * (1.0 - zz) + far * zz;
}

// Along z, then y, then x, through the 4 x 4 x 4 values around the point.
double tricubicDensity(const DensityLookup& d, const glm::dvec3& p) {
    double xx = p.x * double(d.sx), yy = p.y * double(d.sy), zz = p.z * double(d.sz);
    const std::size_t x1 = std::size_t(xx), y1 = std::size_t(yy), z1 = std::size_t(zz);
    xx -= std::floor(xx);
    yy -= std::floor(yy);
    zz -= std::floor(zz);
    std::size_t k[4];
    for (std::size_t i = 0; i < 4; ++i) k[i] = wrapIndex(z1 + i - 1, d.sz);
    float alongZ[4][4];
    for (std::size_t i = 0; i < 4; ++i) {
        const std::size_t ii = wrapIndex(i + x1 - 1, d.sx);
        for (std::size_t j = 0; j < 4; ++j) {
            const std::size_t jj = wrapIndex(j + y1 - 1, d.sy);
            alongZ[i][j] = cubic(float(zz), float(d.at(ii, jj, k[0])), float(d.at(ii, jj, k[1])), float(d.at(ii, jj, k[2])),
                                 float(d.at(ii, jj, k[3])));
        }
    }
    float alongY[4];
    for (std::size_t i = 0; i < 4; ++i) alongY[i] = cubic(float(yy), alongZ[i][0], alongZ[i][1], alongZ[i][2], alongZ[i][3]);
    return cubic(float(xx), alongY[0], alongY[1], alongY[2], alongY[3]);
}

}  // namespace

// density_file df3: the grid's values over the unit cube, 0 outside it; `interpolate` 0 takes the
// nearest value, 1 blends the eight around the point, 2 (and any other) the sixty-four.
double densityFilePattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    const DensityGrid& grid = *pattern.parameters->densityGrid;
    if (grid.sizeX == 0 || grid.sizeY == 0 || grid.sizeZ == 0) return 0.0;
    if (p.x < 0.0 || p.x >= 1.0 || p.y < 0.0 || p.y >= 1.0 || p.z < 0.0 || p.z >= 1.0) return 0.0;
    const DensityLookup d{grid, std::size_t(grid.sizeX), std::size_t(grid.sizeY), std::size_t(grid.sizeZ)};
    double density;
    switch (pattern.parameters->densityInterpolation % 10) {
    case 0: density = nearestDensity(d, p); break;
    case 1: density = trilinearDensity(d, p); break;
    default: density = tricubicDensity(d, p); break;
    }
    return density < 0.0 ? 0.0 : density;
}

// function { ... }: the function of x, y and z, wrapped into [0, 1) from above (not from below).
double functionPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    FunctionContext context;
    context.noiseGenerator = lookup.noiseGenerator;
    const double value = (*pattern.parameters->function)(p.x, p.y, p.z, context);
    return value > 1.0 ? std::fmod(value, 1.0) : value;
}

// pigment_pattern { PIGMENT }: the pigment's grey, 0 where it has no colour.
double pigmentPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    const std::optional<Color> color = findPigmentColor(*pattern.parameters->pigment, p, *lookup.settings, lookup.surface);
    return color ? grey(*color) : 0.0;
}

// image_pattern { ... }: the picture's grey where it covers the point, 0 outside a `once` picture.
// A pattern's picture is data, not colour (dataLookup).
double imagePattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup& lookup) {
    const ImageMap& image = pattern.parameters->image;
    const std::optional<Color> color = imageColor(image, p, dataLookup(image, *lookup.settings));
    if (!color) return 0.0;
    return std::clamp(grey(*color), 0.0, 1.0);
}

// object { OBJECT }: 1 inside the object, 0 outside.
double objectPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    return pattern.parameters->object && inside(*pattern.parameters->object, p) ? 1.0 : 0.0;
}

}  // namespace povtrace
