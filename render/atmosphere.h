#pragma once
// What the atmosphere does to a ray's colour, as POV-Ray 3.7's tracer works it out (trace.cpp:
// ComputeSky, ComputeRainbow, ComputeFog with ComputeConstantFogColour and ComputeGroundFogColour).
// Pure functions of the scene's atmosphere, the ray, how far it went and the colour it brought back.
//
// Where POV-Ray's TraceRay applies them, for every ray but photon rays:
//   1. the ray hits nothing: skyColor() is its colour (in place of the bare background);
//   2. not for shadow rays: applyRainbows();
//   3. the media that fill the scene (Scene::atmosphere);
//   4. applyFogs().
// A shadow ray on its way to a light (ComputeShadowMedia) gets the media and applyFogs() with
// shadowRay true: fog then only dims the light and adds none of its own colour.
//
// Colours carry filter and transmit as POV-Ray's do: the tracer's transmit is what makes the alpha
// channel.

#include "geometry/ray.h"
#include "scene/atmosphere.h"
#include "scene/color.h"
#include "texture/lookup_settings.h"

#include <glm/vec3.hpp>

#include <functional>
#include <optional>
#include <vector>

namespace povtrace {

// The depth POV-Ray gives a ray that hits nothing (BOUND_HUGE): fog and rainbows over it are full.
inline constexpr double kNoHitDepth = 2.0e10;

// The colour of a ray that hits nothing, going in `direction` (unit): the sky sphere's pigments, the
// last written in front, over the background. `alphaBackground`: the picture has an alpha channel
// (+UA). Scenes before #version 3.7 get POV-Ray 3.6's sky, whose filtering differs and whose
// background is clear black with an alpha channel.
Color skyColor(const std::optional<SkySphere>& sky, const glm::dvec3& direction, const Color& background,
               bool alphaBackground, double languageVersion, const LookupSettings& settings);

// The rainbows over a ray that went `depth` (a hit's distance, or kNoHitDepth). `random` gives
// numbers in [0, 1); it is called once per rainbow with jitter that the ray crosses.
Color applyRainbows(const std::vector<Rainbow>& rainbows, const Ray& ray, double depth, const Color& color,
                    const LookupSettings& settings, const std::function<double()>& random);

// The fogs between a ray's origin and `depth` along it (unit direction). Filter is left as it is;
// transmit is dimmed with the light.
Color applyFogs(const std::vector<Fog>& fogs, const Ray& ray, double depth, const Color& color, bool shadowRay,
                const LookupSettings& settings);

// One fog's transmittance over the stretch [depth, depth + width] of the ray, before its colour's
// transmit puts a floor under it (POV-Ray's Compute{Constant,Ground}FogColour).
double fogTransmittance(const Fog& fog, const Ray& ray, double depth, double width, const LookupSettings& settings);

}  // namespace povtrace
