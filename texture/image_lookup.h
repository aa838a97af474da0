#pragma once
// Looking a picture up as POV-Ray 3.7's image_map does: the point projected onto the picture by its
// map_type (planar, spherical, cylindrical, torus), repeating unless `once`, the nearest pixel or an
// interpolation of four (or sixteen), and the file's values decoded for the scene's gamma.

#include "scene/color.h"
#include "scene/image_map.h"
#include "texture/lookup_settings.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace povtrace {

// Empty if the image can be looked up; otherwise what of it cannot.
std::string unevaluatedPart(const ImageMap& image);

// The colour at a point in the pattern's space; nullopt outside a `once` image, where POV-Ray's
// image_map is clear.
std::optional<Color> imageColor(const ImageMap& image, const glm::dvec3& point, const LookupSettings& settings);

}  // namespace povtrace
