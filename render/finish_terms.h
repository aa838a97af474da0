#pragma once
// POV-Ray 3.7's shading terms, each as its own small formula: how much of a light a finish sends
// towards the eye (diffuse, phong, specular, metallic tint), how much of the mirror direction it
// reflects, and how much light a colour lets through. The tracer adds them up.

#include "scene/color.h"
#include "scene/finish.h"
#include "scene/interior.h"

#include <glm/vec3.hpp>

namespace povtrace {

// POV-Ray's weights for the brightness of a colour.
inline double greyscale(const glm::dvec3& c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }

// The light a surface of this colour lets through, per channel: filtered light takes the colour,
// transmitted light does not.
inline glm::dvec3 transmittance(const Color& c) { return c.rgb * c.filter + c.transmit; }

// How much of its own colour a (partly) clear layer shows: 1 - filter - transmit (measured against
// POV-Ray 3.7). Scenes older than 3.7 get POV-Ray's old formula, which weighs filter by the
// brightest channel.
double opacity(const Color& c, double languageVersion);

// Diffuse: the Lambert cosine raised to the brilliance, times diffuse (or the backside's) and the
// layer's opacity.
double diffuseTerm(const Finish& finish, double cosIncidence, bool backside, double layerOpacity);

// Phong: the mirrored eye direction against the light, raised to phong_size. `eye` points from the eye
// to the surface; `normal` faces the eye; `toLight` is a unit vector.
double phongTerm(const Finish& finish, const glm::dvec3& eye, const glm::dvec3& normal, const glm::dvec3& toLight);

// Specular (Blinn): the halfway vector against the normal, raised to 1 / roughness.
double specularTerm(const Finish& finish, const glm::dvec3& eye, const glm::dvec3& normal, const glm::dvec3& toLight);

// What colour a metallic highlight or reflection takes: from `light` towards light x surface as the
// angle of incidence approaches the normal, by POV-Ray's empirical Fresnel curve.
glm::dvec3 metallicTint(double metallic, double cosIncidence, const glm::dvec3& surface, const glm::dvec3& light);

// How strongly the mirror direction is reflected, and the ray weight left for tracing it.
struct Reflectivity {
    glm::dvec3 color{0.0};
    double weight = 0.0;
};
// `cosIncidence` is between the reversed eye ray and the normal; `relativeIor` is used by fresnel.
Reflectivity reflectivity(const Reflection& reflection, double cosIncidence, double relativeIor, double weight);

// The tint of light that has travelled `distance` inside an interior with fade_distance set.
// `shadowRay`: POV-Ray fades shadow rays only when fade_power is above zero.
glm::dvec3 interiorFade(const Interior& interior, double distance, bool shadowRay);

}  // namespace povtrace
