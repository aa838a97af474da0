#pragma once
// text: the glyphs of a string laid out along x as POV-Ray 3.7 lays them out, each extruded from
// z = 0 to z = thickness. POV-Ray makes the text a union of one object per glyph; here the glyphs
// stay in one shape, with a box each, so that a ray tests only the glyphs whose boxes it meets.

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "geometry/shape_hits.h"
#include "geometry/true_type_font.h"
#include "scene/text.h"
#include "scene/transform.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <memory>
#include <vector>

namespace povtrace {

class KdTree;

// A piece of a glyph's outline: a line from p0 to p1, or the quadratic arc from p0 to p2 that p1
// pulls on. The pieces come in the order POV-Ray walks them, which its tests depend on.
struct GlyphSegment {
    glm::dvec2 p0, p1, p2;
    bool curve = false;
    glm::dvec2 lo{0.0}, hi{0.0};  // around its points: a ray that passes this box cannot meet it
};

// One glyph's outline in pieces, in ems, with its origin where the font has it.
struct GlyphShape {
    std::vector<GlyphSegment> segments;
    glm::dvec2 lo{0.0}, hi{0.0};  // around every point, control points included
};

// A glyph with an outline, where the text puts it.
struct PlacedGlyph {
    const GlyphShape* shape = nullptr;
    glm::dvec2 offset{0.0};  // where the glyph's origin lies in the text
    BoundingBox reach;       // around its surface, for a ray to find the glyphs it may meet
};

// POV-Ray's box for a character's object (from the font's box for the glyph, not its outline), in
// the glyph's space, and where the character is placed.
struct CharacterBox {
    BoundingBox box;
    glm::dvec2 offset{0.0};
};

struct TextLayout {
    std::shared_ptr<const TrueTypeFont> font;  // keeps the glyphs' outlines alive
    std::vector<std::unique_ptr<GlyphShape>> shapes;  // one per distinct glyph
    std::vector<PlacedGlyph> glyphs;                  // one per character with an outline
    std::vector<CharacterBox> characterBoxes;  // every character's, the space's included
    double thickness = 1.0;
    std::shared_ptr<const KdTree> tree;  // over the glyphs' reach (null for a few glyphs)
};

// The turn POV-Ray gives every text object before its own modifiers, 0.001 degrees about each axis
// (against cracks where a glyph's wall lies along an axis).
Transform textTurn();

// POV-Ray's bounding box of the text moved by `transform`, which begins with textTurn(). POV-Ray
// keeps the text's box (the union of its characters' boxes) in single precision and boxes it again
// at every transformation: once for the turn, once for the rest here.
BoundingBox textBounds(const TextLayout& layout, const Transform& transform);

// The glyphs of `text` in its font (which must have been found), laid out. Throws FontError.
std::shared_ptr<const TextLayout> layoutText(const Text& text, FontCharset charset = FontCharset::Ascii);

// Every hit of the ray with the text's surface in (minDistance, maxDistance).
void textHits(const Text& text, const Ray& ray, double minDistance, double maxDistance, std::vector<LocalHit>& hits);

// Whether `point` lies inside one of the glyphs, between z = 0 and z = thickness.
bool textInside(const Text& text, const glm::dvec3& point);

// POV-Ray's point-in-glyph test: an odd number of the outline's crossings of the ray from (x, y)
// towards +x.
bool insideGlyph(const GlyphShape& shape, double x, double y);

// The pieces of a glyph's outline.
GlyphShape glyphShape(const Glyph& glyph);

}  // namespace povtrace
