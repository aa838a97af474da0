#include "image/png_indices.h"

#include <zlib.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace povtrace {

namespace {

std::uint32_t bigEndian32(const unsigned char* p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

std::optional<std::string> inflated(const std::string& compressed, std::size_t expected) {
    std::string out(expected, '\0');
    uLongf length = uLongf(expected);
    const int status = uncompress(reinterpret_cast<Bytef*>(out.data()), &length,
                                  reinterpret_cast<const Bytef*>(compressed.data()), uLong(compressed.size()));
    if (status != Z_OK || length != expected) return std::nullopt;
    return out;
}

int paeth(int left, int up, int upLeft) {
    const int estimate = left + up - upLeft;
    const int dl = std::abs(estimate - left), du = std::abs(estimate - up), dul = std::abs(estimate - upLeft);
    return dl <= du && dl <= dul ? left : du <= dul ? up : upLeft;
}

// Undoes the five PNG row filters in place; a palette pixel is at most one byte, so the filters'
// "left" neighbour is always the previous byte.
bool unfilter(std::string& data, std::size_t rowBytes, std::size_t rows) {
    std::vector<unsigned char> previous(rowBytes, 0);
    for (std::size_t row = 0; row < rows; ++row) {
        auto* line = reinterpret_cast<unsigned char*>(&data[row * (rowBytes + 1)]);
        const int filter = line[0];
        unsigned char* bytes = line + 1;
        for (std::size_t i = 0; i < rowBytes; ++i) {
            const int left = i > 0 ? bytes[i - 1] : 0, up = previous[i], upLeft = i > 0 ? previous[i - 1] : 0;
            int predictor = 0;
            switch (filter) {
            case 0: break;
            case 1: predictor = left; break;
            case 2: predictor = up; break;
            case 3: predictor = (left + up) / 2; break;
            case 4: predictor = paeth(left, up, upLeft); break;
            default: return false;
            }
            bytes[i] = static_cast<unsigned char>(bytes[i] + predictor);
        }
        previous.assign(bytes, bytes + rowBytes);
    }
    return true;
}

}  // namespace

std::optional<std::vector<std::uint8_t>> pngPaletteIndices(const std::string& bytes) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    if (bytes.size() < 8 + 25 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0)
        return std::nullopt;
    const unsigned char* header = data + 16;
    const std::uint32_t width = bigEndian32(header), height = bigEndian32(header + 4);
    const int depth = header[8], colorType = header[9], interlace = header[12];
    if (colorType != 3 || interlace != 0 || (depth != 1 && depth != 2 && depth != 4 && depth != 8)) return std::nullopt;
    if (width == 0 || height == 0 || width > (1u << 16) || height > (1u << 16)) return std::nullopt;
    std::string compressed;
    for (std::size_t at = 8; at + 12 <= bytes.size();) {
        const std::size_t length = bigEndian32(data + at);
        if (at + 12 + length > bytes.size()) return std::nullopt;
        if (bytes.compare(at + 4, 4, "IDAT") == 0) compressed.append(bytes, at + 8, length);
        if (bytes.compare(at + 4, 4, "IEND") == 0) break;
        at += length + 12;
    }
    const std::size_t rowBytes = (std::size_t(width) * depth + 7) / 8;
    std::optional<std::string> raw = inflated(compressed, (rowBytes + 1) * height);
    if (!raw || !unfilter(*raw, rowBytes, height)) return std::nullopt;
    std::vector<std::uint8_t> indices(std::size_t(width) * height);
    const int perByte = 8 / depth, mask = (1 << depth) - 1;
    for (std::size_t y = 0; y < height; ++y) {
        const auto* row = reinterpret_cast<const unsigned char*>(&(*raw)[y * (rowBytes + 1) + 1]);
        for (std::size_t x = 0; x < width; ++x) {
            const int shift = 8 - depth * int(x % perByte + 1);
            indices[y * width + x] = std::uint8_t((row[x / perByte] >> shift) & mask);
        }
    }
    return indices;
}

std::optional<std::vector<std::uint8_t>> pngPaletteIndices(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    return pngPaletteIndices(bytes);
}

}  // namespace povtrace
