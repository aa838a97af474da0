#include "parser/height_grids.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace povtrace {

namespace {

// POV-Ray stores a function's value (or each of a pigment's channels) as value * 65535 converted to a
// 16-bit integer without clamping: the fraction is cut off and, as on the x86 machines it runs on,
// the integer wraps around modulo 65536, so that 1.5 gives 32766 and -0.25 gives 49153.
std::uint16_t storedChannel(double value) {
    const float scaled = float(value) * 65535.0f;
    return std::uint16_t(std::int32_t(scaled) & 0xffff);
}

// A stored 16-bit channel read back as a float, as POV-Ray's images give it.
float channelValue(std::uint16_t stored) { return float(stored) / 65535.0f; }

// POV-Ray reads grey PNGs of 8 bits or fewer as a palette of greys and stores each pixel as its
// entry's grey, weighted in floats and cut to a byte: about half the values come out a step low
// (234 as 233).
float pngGreyByte(float value, int bits) {
    const float largest = float((1 << bits) - 1);
    const float entry = float(std::lround(value * largest)) / largest;
    const float grey = entry * 0.297f + entry * 0.589f + entry * 0.114f;
    return float(std::uint8_t(grey * 255.0f));
}

// Palette images give their index times 256; a POT file is a GIF twice as wide as its field, whose left
// half holds the heights' high bytes and right half their low bytes.
HeightGrid heightGridOfIndices(const Image& image, const std::vector<PaletteEntry>& palette, bool pot) {
    const std::vector<std::uint8_t> indices = paletteIndices(image, palette);
    const auto index = [&](int x, int y) { return indices[std::size_t(y) * image.width + x]; };
    HeightGrid grid;
    grid.columns = pot ? image.width / 2 : image.width;
    grid.rows = image.height;
    grid.heights.resize(std::size_t(grid.columns) * grid.rows);
    for (int row = 0; row < grid.rows; ++row) {
        const int y = image.height - 1 - row;
        for (int column = 0; column < grid.columns; ++column)
            grid.heights[std::size_t(row) * grid.columns + column] =
                std::uint16_t(index(column, y) * 256 + (pot ? index(column + grid.columns, y) : 0));
    }
    return grid;
}

}  // namespace

HeightGrid heightGridOfFunction(const Function* function, const VectorFunction* pigment, int columns, int rows,
                                const FunctionContext& context) {
    HeightGrid grid;
    grid.columns = columns, grid.rows = rows;
    grid.heights.resize(std::size_t(columns) * rows);
    for (int row = 0; row < rows; ++row) {
        // The sampled picture's row 0 is at y = 0, and a height field takes its last row as z = 0.
        std::uint16_t* line = &grid.heights[std::size_t(rows - 1 - row) * columns];
        for (int column = 0; column < columns; ++column) {
            double point[3] = {double(column) / (columns - 1), double(row) / (rows - 1), 0.0};
            if (function) {
                const float value = channelValue(storedChannel((*function)(point[0], point[1], point[2], context)));
                line[column] = std::uint16_t(value * 65535.0f);
                continue;
            }
            double color[5] = {};
            pigment->evaluate(point, color, context);
            const float r = channelValue(storedChannel(color[0])), g = channelValue(storedChannel(color[1])),
                        b = channelValue(storedChannel(color[2]));
            // A 16-bit colour picture gives its grey, with POV-Ray's weights.
            line[column] = std::uint16_t((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0f);
        }
    }
    return grid;
}

HeightGrid heightGridOfImage(const Image& image, const std::string& format, const std::vector<PaletteEntry>& palette) {
    if (!palette.empty()) return heightGridOfIndices(image, palette, format == "pot");
    HeightGrid grid;
    grid.columns = image.width;
    grid.rows = image.height;
    grid.heights.resize(image.pixels.size());
    const bool grey = image.fileChannels <= 2;
    const bool pngGrey = grey && format == "png" && image.fileBits <= 8;
    // Files of 8 bits or fewer are read as bytes (POV-Ray widens 1, 2 and 4 bits to 8); floating-point
    // ones go the way of bytes too, since POV-Ray's float pictures say 255 is their largest value.
    const bool wide = image.fileBits > 8;
    const float largest = wide ? 65535.0f : 255.0f;
    const auto stored = [&](float value) { return float(std::lround(value * largest)); };
    for (int row = 0; row < image.height; ++row) {
        // Image row 0 is the top, which is the far edge (z = 1).
        const int y = image.height - 1 - row;
        std::uint16_t* line = &grid.heights[std::size_t(row) * image.width];
        for (int column = 0; column < image.width; ++column) {
            const glm::vec4& p = image.at(column, y);
            if (image.fileBits == 0) {
                // As 8-bit colour below, on the unrounded values (not checked against POV-Ray).
                line[column] = std::uint16_t(std::int64_t((double(p.r) * 256.0 + p.g) * 255.0) & 0xffff);
            } else if (grey) {
                // The grey value as POV-Ray's picture gives it, a float, scaled to 16 bits.
                const float value = pngGrey ? pngGreyByte(p.r, image.fileBits) : stored(p.r);
                line[column] = std::uint16_t(value / largest * 65535.0f);
            } else if (wide) {
                // 16-bit colour: its grey, with POV-Ray's weights.
                const float r = stored(p.r) / largest, g = stored(p.g) / largest, b = stored(p.b) / largest;
                line[column] = std::uint16_t((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0f);
            } else {
                // 8-bit colour: red is the high byte and green the low one, blue is ignored. (POV-Ray 3.7's
                // source reads (r * 255 + g) * 255, but 3.7.0 as shipped gives 256 * red + green, and so
                // do we.)
                line[column] = std::uint16_t(stored(p.r) * 256.0f + stored(p.g));
            }
        }
    }
    return grid;
}

}  // namespace povtrace
