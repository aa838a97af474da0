#pragma once
// text: a string of glyphs from a TrueType font, extruded from z = 0 to z = thickness.

#include <glm/vec3.hpp>

#include <string>

namespace povtrace {

struct Text {
    std::string font;      // the font file as the scene names it
    std::string fontPath;  // where it was found
    std::u32string text;   // the characters, decoded as the scene's charset says
    double thickness = 1.0;
    glm::dvec3 offset{0.0};  // added after each glyph's advance (a float means <f, 0, 0>)
};

}  // namespace povtrace
