#pragma once
// height_field: a grid of heights over the unit square of x-z, height 0 to 1 along y.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace povtrace {

struct HeightGrid {
    int columns = 0;  // along x
    int rows = 0;     // along z
    // rows * columns heights, row 0 at z = 0, as POV-Ray keeps them: 16-bit steps, 65536 to the unit
    // (so the highest, 65535, sits a step below 1).
    std::vector<std::uint16_t> heights;
    std::uint16_t at(int column, int row) const { return heights[std::size_t(row) * columns + column]; }
};

struct HeightField {
    // Where the heights came from: an image file (its format keyword and name) or a function.
    std::string format;  // "png", "tga", ... or "function"
    std::string file;    // the file as found, for images
    int functionColumns = 0, functionRows = 0;  // the function form's resolution
    // The grid; empty where the image could not be read.
    std::shared_ptr<const HeightGrid> grid;
    bool smooth = false;
    double waterLevel = 0.0;  // heights below this are left out
    bool hierarchy = true;
};

}  // namespace povtrace
