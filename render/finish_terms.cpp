#include "render/finish_terms.h"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace povtrace {

namespace {
constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
}

double opacity(const Color& c, double languageVersion) {
    if (languageVersion < 3.7) return 1.0 - (c.filter * std::max({c.rgb.r, c.rgb.g, c.rgb.b}) + c.transmit);
    return 1.0 - c.filter - c.transmit;
}

double diffuseTerm(const Finish& finish, double cosIncidence, bool backside, double layerOpacity) {
    const double diffuse = backside ? finish.backsideDiffuse : finish.diffuse;
    if (diffuse <= 0.0) return 0.0;
    const double c = std::fabs(cosIncidence);
    const double intensity = finish.brilliance != 1.0 ? std::pow(c, finish.brilliance) : c;
    return intensity * diffuse * layerOpacity;
}

double phongTerm(const Finish& finish, const glm::dvec3& eye, const glm::dvec3& normal, const glm::dvec3& toLight) {
    const glm::dvec3 mirrored = eye - 2.0 * glm::dot(eye, normal) * normal;
    const double c = glm::dot(mirrored, toLight);
    if (c <= 0.0) return 0.0;
    // Tight highlights skip the far tail of the power, as POV-Ray does.
    if (finish.phongSize >= 60 && c <= 0.0008) return 0.0;
    return finish.phong * std::pow(c, finish.phongSize);
}

double specularTerm(const Finish& finish, const glm::dvec3& eye, const glm::dvec3& normal, const glm::dvec3& toLight) {
    const glm::dvec3 halfway = 0.5 * (-eye + toLight);
    const double length = glm::length(halfway);
    if (length <= 0.0) return 0.0;
    const double c = glm::dot(halfway, normal) / length;
    if (c <= 0.0) return 0.0;
    const double exponent = finish.roughness != 0.0 ? 1.0 / finish.roughness : 0.0;
    return finish.specular * std::pow(c, exponent);
}

glm::dvec3 metallicTint(double metallic, double cosIncidence, const glm::dvec3& surface, const glm::dvec3& light) {
    const double x = std::fabs(std::acos(cosIncidence)) / (std::numbers::pi / 2);
    const double fresnel = std::clamp(0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903, 0.0, 1.0);
    return light * (glm::dvec3(1.0) + (metallic * (1.0 - fresnel)) * (surface - glm::dvec3(1.0)));
}

Reflectivity reflectivity(const Reflection& reflection, double cosIncidence, double relativeIor, double weight) {
    auto brightest = [](const glm::dvec3& c) { return std::max({c.r, c.g, c.b}); };
    Reflectivity result;
    if (!reflection.fresnel) {
        result.weight = weight * std::max(brightest(reflection.maximum), brightest(reflection.minimum));
        const double fraction = std::fabs(reflection.falloff - 1.0) > kEpsilon
                                    ? std::pow(1.0 - cosIncidence, reflection.falloff)
                                    : 1.0 - cosIncidence;
        if (std::fabs(fraction) < kEpsilon) result.color = reflection.minimum;
        else if (std::fabs(fraction - 1.0) < kEpsilon) result.color = reflection.maximum;
        else result.color = fraction * reflection.maximum + (1.0 - fraction) * reflection.minimum;
        return result;
    }
    // Fresnel's formula for unpolarised light.
    const double squared = relativeIor * relativeIor + cosIncidence * cosIncidence - 1.0;
    if (squared > 0.0) {
        const double g = std::sqrt(squared), c = cosIncidence;
        double f = 0.5 * ((g - c) * (g - c)) / ((g + c) * (g + c));
        f *= 1.0 + ((c * (g + c) - 1.0) * (c * (g + c) - 1.0)) / ((c * (g - c) + 1.0) * (c * (g - c) + 1.0));
        f = std::clamp(f, 0.0, 1.0);
        result.color = f * reflection.maximum + (1.0 - f) * reflection.minimum;
    } else {
        result.color = reflection.maximum;
    }
    result.weight = weight * brightest(result.color);
    return result;
}

glm::dvec3 interiorFade(const Interior& interior, double distance, bool shadowRay) {
    if (std::fabs(interior.fadeDistance) <= kEpsilon) return glm::dvec3(1.0);
    if (shadowRay && interior.fadePower <= 0.0) return glm::dvec3(1.0);
    const glm::dvec3 fadeColor = interior.fadeColor;
    if (interior.fadePower >= 1000)
        return glm::exp(-(glm::dvec3(1.0) - fadeColor) * (distance / interior.fadeDistance));
    const double k = 1.0 + std::pow(distance / interior.fadeDistance, interior.fadePower);
    return fadeColor + (glm::dvec3(1.0) - fadeColor) / k;
}

}  // namespace povtrace
