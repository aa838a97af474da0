#include "parser/height_grids.h"

#include <cmath>
#include <cstdint>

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

HeightGrid heightGridOfImage(const Image& image, const std::string& format) {
    HeightGrid grid;
    grid.columns = image.width;
    grid.rows = image.height;
    grid.heights.resize(image.pixels.size());
    // POV-Ray's TGA and POT height fields carry 16 bits as red (high byte) and green (low byte); other
    // images give their grey value. Image row 0 is the top, which is the far edge (z = 1).
    const bool twoBytes = format == "tga" || format == "pot";
    for (int row = 0; row < image.height; ++row) {
        for (int column = 0; column < image.width; ++column) {
            const glm::vec4& p = image.at(column, image.height - 1 - row);
            const float height = twoBytes ? (std::round(p.r * 255.0f) * 256.0f + std::round(p.g * 255.0f)) / 65535.0f
                                          : p.r == p.g && p.g == p.b ? p.r  // grey as stored, not re-weighted
                                                                      : 0.299f * p.r + 0.587f * p.g + 0.114f * p.b;
            grid.heights[std::size_t(row) * image.width + column] = std::uint16_t(height * 65535.0f);
        }
    }
    return grid;
}

}  // namespace povtrace
