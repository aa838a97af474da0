#pragma once
// A picture used as a pattern: image_map (pigment), bump_map (normal), image_pattern, material_map.
// As in POV-Ray the file is read while the scene is parsed; its values are kept as the file has them
// and decoded (gamma) where they are looked up.

#include "image/image.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace povtrace {

struct ImageMap {
    // gif, tga, iff, ppm, pgm, png, jpeg, tiff, sys, exr, hdr, bmp: as written, or as the file's
    // extension implies when no type is given.
    std::string fileType;
    std::string fileName;
    std::shared_ptr<const Image> picture;  // none: the file could not be read
    // A palette file's indices, pixel by pixel (material_map picks its texture by them).
    std::shared_ptr<const std::vector<std::uint8_t>> paletteIndices;
    // `function W, H { ... }`: a picture computed from a function (fileName empty).
    bool fromFunction = false;
    int functionWidth = 0;
    int functionHeight = 0;

    // `gamma G` or `gamma srgb` (decodingGamma unset, srgb true); unset: POV-Ray's default for the file type.
    std::optional<double> gamma;
    bool srgb = false;
    std::optional<bool> premultiplied;

    // 0 planar, 1 spherical, 2 cylindrical, 5 torus.
    int mapType = 0;
    bool once = false;
    // 0 none, 2 bilinear, 3 bicubic, 4 normalised distance.
    int interpolate = 0;
    enum class Use { Color, Index, Alpha };
    Use use = Use::Color;
    std::optional<double> filterAll;
    std::optional<double> transmitAll;
    std::vector<std::pair<int, double>> filterIndex;    // filter N, F for palette entry N
    std::vector<std::pair<int, double>> transmitIndex;  // transmit N, F
    // Old image_map modifiers, still read: repeat <u, v> and offset <u, v>.
    std::optional<glm::dvec2> repeat;
    std::optional<glm::dvec2> offset;
};

}  // namespace povtrace
