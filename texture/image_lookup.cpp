#include "texture/image_lookup.h"

#include <cmath>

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
    if (!settings.gammaHandling) return value;
    const double linear = decode(image, value);
    return settings.workingGamma == 1.0 ? linear : std::pow(linear, 1.0 / settings.workingGamma);
}

// One pixel, with coordinates wrapped onto the picture (or clamped to its edge for `once`).
Color pixel(const ImageMap& image, double x, double y, const LookupSettings& settings) {
    const Image& picture = *image.picture;
    const double width = picture.width, height = picture.height;
    int ix, iy;
    if (image.once) {
        ix = x < 0.0 ? 0 : x >= width ? picture.width - 1 : int(x);
        iy = y < 0.0 ? 0 : y >= height ? picture.height - 1 : int(y);
    } else {
        while (x < 0.0) x += width;
        while (x >= width) x -= width;
        while (y < 0.0) y += height;
        while (y >= height) y -= height;
        ix = int(x);
        iy = int(y);
    }
    const glm::vec4& value = picture.at(ix, iy);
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

Color sample(const ImageMap& image, double x, double y, const LookupSettings& settings) {
    if (image.interpolate != 2 && image.interpolate != 3 && image.interpolate != 4)
        return pixel(image, x, y, settings);
    x += 0.5;
    y += 0.5;
    const int ix = int(x), iy = int(y);
    Color sum{glm::dvec3(0.0)};
    if (image.interpolate == 3) {
        double wx[4], wy[4];
        cubicWeights(x, wx);
        cubicWeights(y, wy);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                accumulate(sum, pixel(image, ix + i - 2, iy + j - 2, settings), wx[i] * wy[j]);
        return sum;
    }
    double weights[4];
    cornerWeights(image.interpolate, x, y, weights);
    accumulate(sum, pixel(image, ix, iy, settings), weights[0]);
    accumulate(sum, pixel(image, ix - 1, iy, settings), weights[1]);
    accumulate(sum, pixel(image, ix, iy - 1, settings), weights[2]);
    accumulate(sum, pixel(image, ix - 1, iy - 1, settings), weights[3]);
    return sum;
}

}  // namespace

std::string unevaluatedPart(const ImageMap& image) {
    if (image.fromFunction) return "function images";
    if (!image.picture || image.picture->width == 0 || image.picture->height == 0) return "unreadable images";
    if (image.mapType != 0) return "image map_type " + std::to_string(image.mapType);
    if (image.repeat || image.offset) return "image repeat and offset";
    if (image.use != ImageMap::Use::Color || !image.filterIndex.empty() || !image.transmitIndex.empty())
        return "image palettes";
    return {};
}

std::optional<Color> imageColor(const ImageMap& image, const glm::dvec3& point, const LookupSettings& settings) {
    const double width = image.picture->width, height = image.picture->height;
    // x runs across the picture, y up it: its bottom row sits at y = 0.
    if (image.once && (point.x < 0.0 || point.x > 1.0 || point.y < 0.0 || point.y > 1.0)) return std::nullopt;
    double x = std::fmod(point.x * width, width) + kEpsilon;
    double y = std::fmod(point.y * height, height) + kEpsilon;
    const double xx = x / width, yy = y / height;
    if (image.once && (xx > 1.0 || yy > 1.0 || xx < 0.0 || yy < 0.0)) return std::nullopt;
    x -= double(int(xx)) * width;
    y -= double(int(yy)) * height;
    y = height - y;  // picture rows run down
    if (x < 0.0) x += width;
    else if (x >= width) x -= width;
    if (y < 0.0) y += height;
    else if (y >= height) y -= height;
    return sample(image, x, y, settings);
}

}  // namespace povtrace
