#pragma once
// The colour table of a palette image (GIF, or PNG of colour type 3). OpenImageIO hands such images
// over with every pixel expanded to its colour; POV-Ray's height fields and material maps use the
// index instead, which this table gives back wherever its colours are distinct.

#include "image/image.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace povtrace {

using PaletteEntry = std::array<std::uint8_t, 3>;

// The GIF's global colour table or the PNG's PLTE chunk; empty for any other file.
std::vector<PaletteEntry> paletteOf(const std::filesystem::path& path);

// Each pixel's palette index (row-major, as the picture's pixels), found by its colour: where two
// entries share a colour, the first one's index is all the expanded picture can tell; 0 where no
// entry has the pixel's colour.
std::vector<std::uint8_t> paletteIndices(const Image& image, const std::vector<PaletteEntry>& palette);

}  // namespace povtrace
