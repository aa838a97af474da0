#pragma once
// A picture as the renderer makes it: linear floating-point RGBA, row 0 at the top.
// Alpha is opacity (1 - POV-Ray's transmit), as image files store it.

#include <glm/vec4.hpp>

#include <vector>

namespace povtrace {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> pixels;  // width * height, row-major
    // How the file held its values, where the picture was read from one (height fields depend on it):
    // its channels (1 or 2 for grey) and its integer bits per channel (0 for floating point).
    int fileChannels = 4;
    int fileBits = 0;

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h), glm::vec4(0, 0, 0, 1)) {}

    glm::vec4& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
    const glm::vec4& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

}  // namespace povtrace
