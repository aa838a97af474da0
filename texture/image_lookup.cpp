#include "texture/image_lookup.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON, nudging points off pixel edges

// The file's value as linear light: the file type's default curve unless the scene names a gamma for
// the file. POV-Ray 3.7.0 takes PNG, TGA, BMP and the other 8-bit formats as sRGB, but Netpbm files
// (measured with povray 3.7.0.10) and the floating-point formats as linear.
double decode(const ImageMap& image, double value) {
    if (image.gamma) return std::pow(value, *image.gamma);
    const bool linearFile = image.fileType == "exr" || image.fileType == "hdr" || image.fileType == "ppm" ||
                            image.fileType == "pgm";
    if (linearFile && !image.srgb) return value;
    return value <= 0.04045 ? value / 12.92 : std::pow((value + 0.055) / 1.055, 2.4);
}

double fromFile(const ImageMap& image, double value, const LookupSettings& settings) {
    if (!settings.gammaHandling || (settings.imagesInWorkingGamma && !image.gamma && !image.srgb)) return value;
    const double linear = decode(image, value);
    return settings.workingGamma == 1.0 ? linear : std::pow(linear, 1.0 / settings.workingGamma);
}

// The pixel a position falls in, wrapped onto the picture (or clamped to its edge for `once`).
std::pair<int, int> pixelAt(const ImageMap& image, double x, double y) {
    const Image& picture = *image.picture;
    const double width = picture.width, height = picture.height;
    if (image.once)
        return {x < 0.0 ? 0 : x >= width ? picture.width - 1 : int(x), y < 0.0 ? 0 : y >= height ? picture.height - 1 : int(y)};
    while (x < 0.0) x += width;
    while (x >= width) x -= width;
    while (y < 0.0) y += height;
    while (y >= height) y -= height;
    return {int(x), int(y)};
}

Color pixel(const ImageMap& image, double x, double y, const LookupSettings& settings) {
    const auto [ix, iy] = pixelAt(image, x, y);
    const glm::vec4& value = image.picture->at(ix, iy);
    Color color;
    for (int i = 0; i < 3; ++i) color.rgb[i] = fromFile(image, value[i], settings);
    color.transmit = 1.0 - value.a + image.transmitAll.value_or(0.0);
    color.filter = image.filterAll.value_or(0.0);
    return color;
}

void accumulate(Color& sum, const Color& c, double weight) {
    sum.rgb += c.rgb * weight;
    sum.filter += c.filter * weight;
    sum.transmit += c.transmit * weight;
}

// Bilinear (2) and normalised-distance (4) weights of the four pixels around (x, y), both already
// moved by half a pixel.
void cornerWeights(int type, double x, double y, double weights[4]) {
    const double p = x - int(x), q = y - int(y);
    if (type == 4) {
        auto inverseSquare = [](double a, double b) { return 1.0 / (a * a + b * b); };
        const double w[4] = {inverseSquare(1 - p, 1 - q), inverseSquare(p, 1 - q), inverseSquare(1 - p, q),
                             inverseSquare(p, q)};
        const double total = w[0] + w[1] + w[2] + w[3];
        for (int i = 0; i < 4; ++i) weights[i] = w[i] / total;
        return;
    }
    weights[0] = p * q;
    weights[1] = (1 - p) * q;
    weights[2] = p * (1 - q);
    weights[3] = (1 - p) * (1 - q);
}

void cubicWeights(double x, double weights[4]) {
    const double p = x - int(x), q = 1 - p;
    weights[0] = -0.5 * p * q * q;
    weights[1] = 0.5 * q * (q * (3 * p + 1) + 1);
    weights[2] = 0.5 * p * (p * (3 * q + 1) + 1);
    weights[3] = -0.5 * q * p * p;
}

// Calls visit(x, y, weight) for each pixel the interpolation blends at (x, y): the nearest alone, the
// four around it (bilinear, normalised distance) or sixteen (bicubic).
template <typename Visit>
void blend(const ImageMap& image, double x, double y, Visit&& visit) {
    if (image.interpolate != 2 && image.interpolate != 3 && image.interpolate != 4) {
        visit(x, y, 1.0);
        return;
    }
    x += 0.5;
    y += 0.5;
    const int ix = int(x), iy = int(y);
    if (image.interpolate == 3) {
        double wx[4], wy[4];
        cubicWeights(x, wx);
        cubicWeights(y, wy);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) visit(ix + i - 2, iy + j - 2, wx[i] * wy[j]);
        return;
    }
    double weights[4];
    cornerWeights(image.interpolate, x, y, weights);
    visit(ix, iy, weights[0]);
    visit(ix - 1, iy, weights[1]);
    visit(ix, iy - 1, weights[2]);
    visit(ix - 1, iy - 1, weights[3]);
}

Color sample(const ImageMap& image, double x, double y, const LookupSettings& settings) {
    if (image.interpolate != 2 && image.interpolate != 3 && image.interpolate != 4)
        return pixel(image, x, y, settings);
    Color sum{glm::dvec3(0.0)};
    blend(image, x, y, [&](double px, double py, double weight) { accumulate(sum, pixel(image, px, py, settings), weight); });
    return sum;
}

// The angle of (x, z) from the x axis about y, as a fraction of a turn in [0, 1).
double turnAboutY(double x, double z, double length) {
    if (z == 0.0) return x > 0 ? 0.0 : 0.5;
    const double theta = std::acos(x / length);
    return (z < 0.0 ? 2 * M_PI - theta : theta) / (2 * M_PI);
}

// Where a point falls on the picture, in pixels before wrapping, for each map_type: planar (0) takes
// x and y, spherical (1) longitude and latitude, cylindrical (2) the angle about y and the height,
// torus (5, major radius 1) the angles about y and about the tube. Nothing where the mapping has no
// value (the centre of a sphere, the axis of a cylinder, outside a `once` image).
std::optional<glm::dvec2> mapped(const ImageMap& image, const glm::dvec3& p, double width, double height) {
    switch (image.mapType) {
    case 1: {
        const double length = glm::length(p);
        if (length == 0.0) return std::nullopt;
        const glm::dvec3 d = p / length;
        const double around = std::sqrt(d.x * d.x + d.z * d.z);
        const double u = around == 0.0 ? 0.0 : turnAboutY(d.x, d.z, around);
        return glm::dvec2(u * width, (0.5 + std::asin(d.y) / M_PI) * height);
    }
    case 2: {
        if (image.once && (p.y < 0.0 || p.y > 1.0)) return std::nullopt;
        const double v = std::fmod(p.y * height, height);
        const double length = glm::length(p);
        if (length == 0.0) return std::nullopt;
        const double x = p.x / length, z = p.z / length;
        const double around = std::sqrt(x * x + z * z);
        if (around == 0.0) return std::nullopt;
        return glm::dvec2(turnAboutY(x, z, around) * width, v);
    }
    case 5: {
        constexpr double kMajorRadius = 1.0;
        const double around = std::sqrt(p.x * p.x + p.z * p.z);
        if (around == 0.0) return std::nullopt;
        const double theta = -turnAboutY(p.x, p.z, around);
        const double x = around - kMajorRadius;
        double phi = std::acos(-x / std::sqrt(x * x + p.y * p.y));
        if (p.y > 0.0) phi = 2 * M_PI - phi;
        return glm::dvec2(-theta * width, phi / (2 * M_PI) * height);
    }
    default:
        if (image.once && (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0)) return std::nullopt;
        return glm::dvec2(std::fmod(p.x * width, width), std::fmod(p.y * height, height));
    }
}

}  // namespace

std::string unevaluatedPart(const ImageMap& image) {
    if (image.fromFunction) return "function images";
    if (!image.picture || image.picture->width == 0 || image.picture->height == 0) return "unreadable images";
    if (image.repeat || image.offset) return "image repeat and offset";
    if (image.use != ImageMap::Use::Color || !image.filterIndex.empty() || !image.transmitIndex.empty())
        return "image palettes";
    return {};
}

LookupSettings dataLookup(const ImageMap& image, LookupSettings settings) {
    if (image.gamma || image.srgb) settings.workingGamma = 1.0;
    else settings.gammaHandling = false;
    return settings;
}

std::optional<glm::dvec2> imagePosition(const ImageMap& image, const glm::dvec3& point) {
    const double width = image.picture->width, height = image.picture->height;
    // x runs across the picture, y up it: its bottom row sits at y = 0.
    const std::optional<glm::dvec2> at = mapped(image, point, width, height);
    if (!at) return std::nullopt;
    double x = at->x + kEpsilon;
    double y = at->y + kEpsilon;
    const double xx = x / width, yy = y / height;
    if (image.once && (xx > 1.0 || yy > 1.0 || xx < 0.0 || yy < 0.0)) return std::nullopt;
    x -= double(int(xx)) * width;
    y -= double(int(yy)) * height;
    y = height - y;  // picture rows run down
    if (x < 0.0) x += width;
    else if (x >= width) x -= width;
    if (y < 0.0) y += height;
    else if (y >= height) y -= height;
    return glm::dvec2(x, y);
}

Color imageSample(const ImageMap& image, double x, double y, const LookupSettings& settings) {
    return sample(image, x, y, settings);
}

std::optional<int> imageIndexSample(const ImageMap& image, double x, double y) {
    if (!image.paletteIndices) return std::nullopt;
    const int width = image.picture->width;
    double sum = 0.0;
    blend(image, x, y, [&](double px, double py, double weight) {
        const auto [ix, iy] = pixelAt(image, px, py);
        sum += weight * (*image.paletteIndices)[std::size_t(iy) * width + ix];
    });
    return int(sum);
}

int materialIndex(const ImageMap& image, const glm::dvec3& point) {
    const std::optional<glm::dvec2> at = imagePosition(image, point);
    if (!at) return 0;
    const Image& picture = *image.picture;
    const int x = std::clamp(int(at->x), 0, picture.width - 1), y = std::clamp(int(at->y), 0, picture.height - 1);
    if (image.paletteIndices) return (*image.paletteIndices)[std::size_t(y) * picture.width + x];
    return int(picture.at(x, y).r * 255.0f);
}

std::optional<Color> imageColor(const ImageMap& image, const glm::dvec3& point, const LookupSettings& settings) {
    const std::optional<glm::dvec2> at = imagePosition(image, point);
    if (!at) return std::nullopt;
    return sample(image, at->x, at->y, settings);
}

}  // namespace povtrace
