#pragma once
// A TrueType font file read the way POV-Ray 3.7 reads it for `text`: the tables head, maxp, loca,
// hhea, hmtx, cmap (formats 0, 4 and 6) and kern (format 0), and glyph outlines from glyf, composite
// glyphs included. POV-Ray's reading has quirks that show in its pictures, and they are kept:
//  - the cmap subtable is the first one whose platform (its encoding is not looked at) comes first
//    in the charset's order and whose format is known;
//  - a glyph's box is the one glyf records, widened by its points; for a composite glyph, whose
//    points are already in ems, the widening compares ems with font units and truncates;
//  - an outline is read from its loca offset whatever its length, so an empty glyph other than the
//    space character's reads the glyph stored after it; the space character has no outline at all;
//  - each subtable of kern is read with the coverage of the first.
// Fonts are read once per path and shared; so are their glyphs, which are read on first use.

#include <glm/vec2.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace povtrace {

// A font file that cannot be read as a TrueType font.
class FontError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One closed outline: its points in ems (font units divided by unitsPerEm), and whether each lies on
// the curve (else it is the control point of a quadratic). The first point comes again at the end,
// flag included, as POV-Ray stores it; POV-Ray treats the first point as on the curve in any case.
struct GlyphContour {
    std::vector<glm::dvec2> points;
    std::vector<bool> onCurve;
};

struct Glyph {
    std::uint16_t index = 0;         // the glyph the character maps to
    std::uint16_t metricsIndex = 0;  // whose advance and side bearing it takes (USE_MY_METRICS)
    // The box in font units, as POV-Ray works it out (see above); all zero for the space character.
    std::int16_t xMin = 0, yMin = 0, xMax = 0, yMax = 0;
    std::vector<GlyphContour> contours;
};

// Which cmap platform comes first: POV-Ray's `charset ascii` (the default) looks at Macintosh
// subtables first, utf8 and sys at Unicode ones.
enum class FontCharset { Ascii, Utf8 };

class TrueTypeFont {
public:
    // The font at `path`, read on first use and shared afterwards. Throws FontError.
    static std::shared_ptr<const TrueTypeFont> load(const std::string& path, FontCharset charset = FontCharset::Ascii);

    // Reads the tables of the font in `bytes`. Throws FontError.
    TrueTypeFont(std::vector<std::uint8_t> bytes, FontCharset charset);

    int unitsPerEm() const { return unitsPerEm_; }
    int glyphCount() const { return int(loca_.size()); }

    // The glyph that `character` maps to (glyph 0, the font's "missing" glyph, when none), read on
    // first use. The reference stays valid as long as the font. Throws FontError.
    const Glyph& glyph(char32_t character) const;

    // The glyph index cmap gives `character`, 0 when none.
    std::uint16_t glyphIndex(char32_t character) const;

    struct HorizontalMetric {
        std::uint16_t advanceWidth = 0;
        std::int16_t leftSideBearing = 0;
    };
    HorizontalMetric metric(std::uint16_t glyphIndex) const;

    // The kerning between glyph `left` (a cmap index) and glyph `right` (a metrics index), in font
    // units, along the line and across it, as POV-Ray sums and limits the kern subtables' pairs.
    glm::ivec2 kerning(std::uint16_t left, std::uint16_t right) const;

private:
    struct KernPair {
        std::uint16_t left, right;
        std::int16_t value;
    };
    struct KernSubtable {
        std::uint16_t coverage = 0;
        std::vector<KernPair> pairs;
    };
    struct CharacterMap {
        int format = -1;       // -1: no usable subtable
        std::size_t data = 0;  // where the subtable's fields after format, length and version start
        // Format 4's segments.
        std::vector<std::uint16_t> endCode, startCode, idDelta, idRangeOffset;
        std::size_t idRangeOffsetAt = 0;
    };

    void readTables(FontCharset charset);
    void readCharacterMap(std::size_t cmap, FontCharset charset);
    Glyph readGlyph(std::uint16_t index, char32_t character) const;
    struct Outline;
    Outline readOutline(std::uint16_t index, char32_t character, int depth) const;

    std::vector<std::uint8_t> bytes_;
    int unitsPerEm_ = 0;
    std::size_t glyf_ = 0;
    std::vector<std::uint32_t> loca_;
    std::vector<HorizontalMetric> hmtx_;
    std::vector<KernSubtable> kern_;
    CharacterMap cmap_;

    // POV-Ray's two glyph caches: by character, then by glyph index (so that a character sharing a
    // glyph with one read before gets that one's outline, the space's emptiness included).
    mutable std::mutex mutex_;
    mutable std::map<char32_t, const Glyph*> byCharacter_;
    mutable std::map<std::uint16_t, std::unique_ptr<Glyph>> byIndex_;
};

}  // namespace povtrace
