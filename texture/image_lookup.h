#pragma once
// Looking a picture up as POV-Ray 3.7's image_map does: the point projected onto the picture by its
// map_type (planar, spherical, cylindrical, torus), repeating unless `once`, the nearest pixel or an
// interpolation of four (or sixteen), and the file's values decoded for the scene's gamma.

#include "scene/color.h"
#include "scene/image_map.h"
#include "texture/lookup_settings.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace povtrace {

// Empty if the image can be looked up; otherwise what of it cannot.
std::string unevaluatedPart(const ImageMap& image);

// The settings to look up a picture read as data (image_pattern, bump_map) with: POV-Ray takes the
// file's values as they are unless the scene names the file's gamma, and then decodes by it alone.
LookupSettings dataLookup(const ImageMap& image, LookupSettings settings);

// Where a point in the pattern's space falls on the picture, in pixels from its top-left corner,
// wrapped onto it; nullopt outside a `once` image or where the projection has no value.
std::optional<glm::dvec2> imagePosition(const ImageMap& image, const glm::dvec3& point);

// The picture's colour at a position imagePosition gives, interpolated as the image says.
Color imageSample(const ImageMap& image, double x, double y, const LookupSettings& settings);

// A palette picture's index at such a position, the indices interpolated as the image says and the
// blend cut to an integer, as POV-Ray blends them; nullopt for a picture without a palette.
std::optional<int> imageIndexSample(const ImageMap& image, double x, double y);

// material_map's choice at a point in the pattern's space: the palette index of the pixel there, or
// for other pictures its red byte; 0 off a `once` image.
int materialIndex(const ImageMap& image, const glm::dvec3& point);

// The colour at a point in the pattern's space; nullopt outside a `once` image, where POV-Ray's
// image_map is clear.
std::optional<Color> imageColor(const ImageMap& image, const glm::dvec3& point, const LookupSettings& settings);

}  // namespace povtrace
