#include "image/palette.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <unordered_map>

namespace povtrace {

namespace {

std::uint32_t bigEndian32(const unsigned char* p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

std::vector<PaletteEntry> entriesAt(const std::string& bytes, std::size_t offset, std::size_t count) {
    std::vector<PaletteEntry> palette;
    if (offset + 3 * count > bytes.size()) return palette;
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + offset;
    for (std::size_t i = 0; i < count; ++i, p += 3) palette.push_back({p[0], p[1], p[2]});
    return palette;
}

// GIF: a 13-byte header whose packed byte 10 has the table's flag (bit 7) and size (2^(n+1)).
std::vector<PaletteEntry> gifPalette(const std::string& bytes) {
    if (bytes.size() < 13 || !(static_cast<unsigned char>(bytes[10]) & 0x80)) return {};
    return entriesAt(bytes, 13, std::size_t(2) << (static_cast<unsigned char>(bytes[10]) & 7));
}

// PNG: chunks of length, type, data, CRC after the 8-byte signature; IHDR's colour type is byte 9 of its data.
std::vector<PaletteEntry> pngPalette(const std::string& bytes) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    if (bytes.size() < 8 + 25 || data[8 + 8 + 9] != 3) return {};
    for (std::size_t at = 8; at + 8 <= bytes.size();) {
        const std::uint32_t length = bigEndian32(data + at);
        if (bytes.compare(at + 4, 4, "PLTE") == 0) return entriesAt(bytes, at + 8, length / 3);
        if (bytes.compare(at + 4, 4, "IDAT") == 0) break;
        at += std::size_t(length) + 12;
    }
    return {};
}

}  // namespace

std::vector<PaletteEntry> paletteOf(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (bytes.compare(0, 3, "GIF") == 0) return gifPalette(bytes);
    if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return pngPalette(bytes);
    return {};
}

std::vector<std::uint8_t> paletteIndices(const Image& image, const std::vector<PaletteEntry>& palette) {
    const auto key = [](int r, int g, int b) { return std::uint32_t(r) << 16 | std::uint32_t(g) << 8 | std::uint32_t(b); };
    std::unordered_map<std::uint32_t, std::uint8_t> indexOf;
    for (std::size_t i = std::min<std::size_t>(palette.size(), 256); i-- > 0;)
        indexOf[key(palette[i][0], palette[i][1], palette[i][2])] = std::uint8_t(i);
    std::vector<std::uint8_t> indices(image.pixels.size(), 0);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const glm::vec4& p = image.pixels[i];
        const auto found = indexOf.find(key(int(std::lround(p.r * 255)), int(std::lround(p.g * 255)), int(std::lround(p.b * 255))));
        if (found != indexOf.end()) indices[i] = found->second;
    }
    return indices;
}

}  // namespace povtrace
