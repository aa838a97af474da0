#include "render/atmosphere.h"

#include "render/finish_terms.h"
#include "scene/noise.h"
#include "texture/pigment_color.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

glm::dvec3 skyPoint(const SkySphere& sky, const glm::dvec3& direction) {
    return glm::dvec3(sky.transform.inverse * glm::dvec4(direction, 1.0));
}

// POV-Ray 3.6's sky (kept for older scenes): each layer's share is what the layers in front of it
// let through, summed as filter and transmit, and the background shows through the product of
// all the layers' colours.
Color skyBefore37(const std::optional<SkySphere>& sky, const glm::dvec3& direction, const Color& background,
                  bool alphaBackground, const LookupSettings& settings) {
    // With an alpha channel the sky is clear black (associated alpha).
    if (alphaBackground) return {glm::dvec3(0.0), 0.0, 1.0};
    if (!sky || sky->pigments.empty()) return background;
    const glm::dvec3 p = skyPoint(*sky, direction);
    glm::dvec3 sum(0.0);
    Color through{glm::dvec3(1.0), 1.0, 1.0};  // the product of the layers, all five channels
    double trans = 1.0;
    for (auto layer = sky->pigments.rbegin(); layer != sky->pigments.rend(); ++layer) {
        const Color c = pigmentColor(*layer, p, settings);
        sum += c.rgb * (trans * (1.0 - c.filter - c.transmit));
        through.rgb *= c.rgb;
        through.filter *= c.filter;
        through.transmit *= c.transmit;
        trans = std::fabs(through.filter) + std::fabs(through.transmit);
    }
    sum *= sky->emission;
    Color result;
    result.rgb = sum + background.rgb * (through.rgb * through.filter + through.transmit);
    result.filter = background.filter * through.filter;
    result.transmit = background.transmit * through.transmit;
    return result;
}

// POV-Ray 3.7's sky: the layers as a layered texture on a real sphere would be, and the background
// behind them as one more plain layer.
Color sky37(const std::optional<SkySphere>& sky, const glm::dvec3& direction, const Color& background,
            const LookupSettings& settings) {
    glm::dvec3 sum(0.0);
    glm::dvec3 through(1.0);  // what the layers so far let pass, per channel
    if (sky && !sky->pigments.empty()) {
        const glm::dvec3 p = skyPoint(*sky, direction);
        for (auto layer = sky->pigments.rbegin(); layer != sky->pigments.rend(); ++layer) {
            const Color c = pigmentColor(*layer, p, settings);
            sum += c.rgb * (1.0 - c.filter - c.transmit) * through * sky->emission;
            through *= transmittance(c);
        }
    }
    // POV-Ray 3.7.0.10 keeps the background's filter and transmit with or without an alpha channel
    // (a background rgbt <1, 1, 1, 0.5> shows grey 0.5 in a picture without one), although the 3.7
    // source of 2013 sets them to 0 there.
    sum += background.rgb * (1.0 - background.filter - background.transmit) * through;
    through *= transmittance(background);
    return {sum, 0.0, std::min(1.0, std::fabs(greyscale(through)))};
}

// Ground fog's mean density over the stretch between heights `start` and `end`, in units of fog_alt
// above fog_offset: 1 at and below 0, 1 / (1 + h^2) above, whose integral is atan.
double groundFogDensity(double start, double end) {
    if (start <= 0.0) return end <= 0.0 ? 1.0 : (std::atan(end) - start) / (end - start);
    if (end <= 0.0) return (std::atan(start) - end) / (start - end);
    const double delta = start - end;
    if (std::fabs(delta) > kEpsilon) return (std::atan(start) - std::atan(end)) / delta;
    return 1.0 / (start * start + 1.0);
}

// Turbulence thins the fog over a stretch `width` long, the less the longer the stretch.
double turbulentWidth(const Fog& fog, const glm::dvec3& at, double width, const LookupSettings& settings) {
    const Turbulence& t = *fog.turbulence;
    const glm::dvec3 p = at * t.amount;
    const double k = std::exp(-width / fog.distance);
    const double noise = turbulence(p, TurbulenceParameters{t.octaves, t.lambda, t.omega}, settings.noiseGenerator);
    return width * (1.0 - k * std::min(1.0, noise * fog.turbulenceDepth));
}

}  // namespace

Color skyColor(const std::optional<SkySphere>& sky, const glm::dvec3& direction, const Color& background,
               bool alphaBackground, double languageVersion, const LookupSettings& settings) {
    if (languageVersion < 3.7) return skyBefore37(sky, direction, background, alphaBackground, settings);
    return sky37(sky, direction, background, settings);
}

Color applyRainbows(const std::vector<Rainbow>& rainbows, const Ray& ray, double depth, const Color& color,
                    const LookupSettings& settings, const std::function<double()>& random) {
    // POV-Ray keeps its rainbows newest first.
    Color total{glm::dvec3(0.0), 1.0, 1.0};
    int count = 0;
    for (auto rainbow = rainbows.rbegin(); rainbow != rainbows.rend(); ++rainbow) {
        if (!rainbow->pigment || rainbow->distance == 0.0 || rainbow->width == 0.0) continue;
        // The angle from the rainbow's up vector, in the plane across its direction.
        const double x = glm::dot(ray.direction, rainbow->right);
        double y = glm::dot(ray.direction, rainbow->up);
        const double l = x * x + y * y;
        if (l > 0.0) y /= std::sqrt(l);
        const double angle = std::fabs(std::acos(y));
        if (angle > rainbow->arcAngle) continue;
        const double toAntisolar = glm::dot(ray.direction, rainbow->direction);
        if (toAntisolar < 0.0) continue;
        double index = (std::acos(toAntisolar) - rainbow->angle) / rainbow->width;
        if (rainbow->jitter > 0.0) index += (2.0 * random() - 1.0) * rainbow->jitter;
        if (index < 0.0 || index > 1.0 - kEpsilon) continue;
        const Color c = pigmentColor(*rainbow->pigment, glm::dvec3(index, 0.0, 0.0), settings);
        double fade = 0.0;
        if (rainbow->falloffWidth > 0.0 && angle > rainbow->falloffAngle) {
            fade = (angle - rainbow->falloffAngle) / rainbow->falloffWidth;
            fade = (3.0 - 2.0 * fade) * fade * fade;
        }
        // What is left of the scene behind: distance dims the rainbow; the map colour's transmit is
        // the least that shows through it.
        double k = std::exp(-depth / rainbow->distance);
        k = std::max(k, fade * (1.0 - c.transmit) + c.transmit);
        const double ki = 1.0 - k;
        const double f = c.filter * ki;
        total.rgb += k * color.rgb * ((1.0 - f) + f * c.rgb) + ki * c.rgb;
        total.filter *= k * c.filter;
        total.transmit *= k * c.transmit;
        ++count;
    }
    if (count == 0) return color;
    Color result;
    result.rgb = total.rgb / double(count);
    result.filter = color.filter * total.filter;
    result.transmit = color.transmit * total.transmit;
    return result;
}

double fogTransmittance(const Fog& fog, const Ray& ray, double depth, double width, const LookupSettings& settings) {
    if (fog.type != 2) {
        if (fog.turbulence) {
            const double middle = depth + width / 2.0;
            width = turbulentWidth(fog, ray.at(middle), width, settings);
        }
        return std::exp(-width / fog.distance);
    }
    const glm::dvec3 p1 = ray.at(depth);
    const glm::dvec3 p2 = p1 + ray.direction * width;
    const double start = (glm::dot(p1, fog.up) - fog.offset) / fog.altitude;
    const double end = (glm::dot(p2, fog.up) - fog.offset) / fog.altitude;
    const double density = groundFogDensity(start, end);
    if (fog.turbulence) width = turbulentWidth(fog, (p1 + p2) * 0.5, width, settings);
    return std::exp(-width * density / fog.distance);
}

Color applyFogs(const std::vector<Fog>& fogs, const Ray& ray, double depth, const Color& color, bool shadowRay,
                const LookupSettings& settings) {
    glm::dvec3 attenuation(1.0);
    glm::dvec3 glow(0.0);
    // POV-Ray keeps its fogs newest first.
    for (auto fog = fogs.rbegin(); fog != fogs.rend(); ++fog) {
        if (std::fabs(fog->distance) <= kEpsilon) continue;
        const Color& c = fog->color;
        const double att = std::max(fogTransmittance(*fog, ray, 0.0, depth, settings), c.transmit);
        attenuation *= att * ((1.0 - c.filter) + c.filter * c.rgb);
        if (!shadowRay) glow += (1.0 - att) * c.rgb;
    }
    Color result = color;
    result.rgb = glow + attenuation * color.rgb;
    result.transmit = color.transmit * greyscale(attenuation);
    return result;
}

}  // namespace povtrace
