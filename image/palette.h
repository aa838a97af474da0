#pragma once
// The colour table of a palette image (GIF, or PNG of colour type 3). OpenImageIO hands such images
// over with every pixel expanded to its colour; POV-Ray's height fields use the index instead, which
// this table gives back wherever its colours are distinct.

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace povtrace {

using PaletteEntry = std::array<std::uint8_t, 3>;

// The GIF's global colour table or the PNG's PLTE chunk; empty for any other file.
std::vector<PaletteEntry> paletteOf(const std::filesystem::path& path);

}  // namespace povtrace
