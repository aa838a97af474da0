#pragma once
// The stored palette indices of a PNG of colour type 3, read from its IDAT stream. Its expanded colours
// cannot give them back where two entries share a colour (bumpmap_.png repeats white fifteen times),
// and bump_map, material_map and height fields use the index itself.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace povtrace {

// Row-major indices, top row first; nullopt for any other file, an interlaced one or a damaged one.
std::optional<std::vector<std::uint8_t>> pngPaletteIndices(const std::string& fileBytes);
std::optional<std::vector<std::uint8_t>> pngPaletteIndices(const std::filesystem::path& path);

}  // namespace povtrace
