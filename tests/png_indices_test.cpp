// Reading a palette PNG's stored indices: small files put together by hand, their pixel data in a
// zlib stream of one stored (uncompressed) deflate block.
#include "image/png_indices.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace povtrace {
namespace {

void put32(std::string& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(char((v >> shift) & 0xff));
}

void chunk(std::string& out, const char* type, const std::string& data) {
    put32(out, std::uint32_t(data.size()));
    out += type;
    out += data;
    put32(out, 0);  // the reader does not check CRCs
}

std::string zlibStored(const std::string& data) {
    std::uint32_t a = 1, b = 0;
    for (unsigned char c : data) a = (a + c) % 65521, b = (b + a) % 65521;
    std::string out = "\x78\x01";
    out.push_back('\x01');  // final block, stored
    const std::uint16_t length = std::uint16_t(data.size());
    out.push_back(char(length & 0xff)), out.push_back(char(length >> 8));
    out.push_back(char(~length & 0xff)), out.push_back(char((~length >> 8) & 0xff));
    out += data;
    put32(out, b << 16 | a);
    return out;
}

std::string png(int width, int height, int depth, int colorType, const std::string& filteredRows) {
    std::string out = "\x89PNG\r\n\x1a\n";
    std::string header;
    put32(header, std::uint32_t(width));
    put32(header, std::uint32_t(height));
    header += char(depth);
    header += char(colorType);
    header += std::string(3, '\0');  // compression, filter method, no interlace
    chunk(out, "IHDR", header);
    chunk(out, "PLTE", std::string(3 * 16, '\xff'));  // every entry white: the colours tell nothing
    chunk(out, "IDAT", zlibStored(filteredRows));
    chunk(out, "IEND", "");
    return out;
}

TEST(PngIndices, UndoesTheRowFilters) {
    // Row 0 filtered "sub" (each byte the difference from its left neighbour): 3, +2, +4 -> 3 5 9.
    // Row 1 filtered "up" (the difference from the byte above): +1, +0, -2 -> 4 5 7.
    const std::string rows = std::string("\x01\x03\x02\x04", 4) + std::string("\x02\x01\x00\xfe", 4);
    const auto indices = pngPaletteIndices(png(3, 2, 8, 3, rows));
    ASSERT_TRUE(indices.has_value());
    EXPECT_EQ(*indices, (std::vector<std::uint8_t>{3, 5, 9, 4, 5, 7}));
}

TEST(PngIndices, UnpacksFourBitPixelsHighNibbleFirst) {
    const auto indices = pngPaletteIndices(png(3, 1, 4, 3, std::string("\x00\x1f\x70", 3)));
    ASSERT_TRUE(indices.has_value());
    EXPECT_EQ(*indices, (std::vector<std::uint8_t>{1, 15, 7}));
}

TEST(PngIndices, OnlyPaletteFilesHaveIndices) {
    EXPECT_FALSE(pngPaletteIndices(png(1, 1, 8, 0, std::string("\x00\x05", 2))).has_value());  // grey
    EXPECT_FALSE(pngPaletteIndices(std::string("GIF89a")).has_value());
}

}  // namespace
}  // namespace povtrace
