#pragma once
// The 16-bit heights of a height_field, as POV-Ray 3.7 derives them from an image file or samples them
// from a function at parse time.

#include "image/image.h"
#include "image/palette.h"
#include "scene/function.h"
#include "scene/height_field.h"

#include <string>

namespace povtrace {

// From a picture read from a file of the given format keyword ("png", "tga", "pot", ...), with the
// file's colour table where it has one (paletteOf).
HeightGrid heightGridOfImage(const Image& image, const std::string& format,
                             const std::vector<PaletteEntry>& palette = {});

// `function COLUMNS, ROWS { ... }`: a float function, or a pigment function (exactly one of the two
// non-null), sampled at x = column / (COLUMNS - 1), y = row / (ROWS - 1), z = 0.
HeightGrid heightGridOfFunction(const Function* function, const VectorFunction* pigment, int columns, int rows,
                                const FunctionContext& context);

}  // namespace povtrace
