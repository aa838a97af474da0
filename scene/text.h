#pragma once
// text: a string of glyphs from a TrueType font, extruded from z = 0 to z = thickness.

#include <glm/vec3.hpp>

#include <memory>
#include <string>

namespace povtrace {

struct TextLayout;  // geometry/text.h

struct Text {
    std::string font;      // the font file as the scene names it
    std::string fontPath;  // where it was found
    std::u32string text;   // the characters, decoded as the scene's charset says
    double thickness = 1.0;
    glm::dvec3 offset{0.0};  // added after each glyph's advance (a float f means <f, f, f>)
    // The glyphs laid out, built by the geometry module once the text is read (none without a
    // font). Copies of a declared text share it.
    std::shared_ptr<const TextLayout> layout;
};

}  // namespace povtrace
