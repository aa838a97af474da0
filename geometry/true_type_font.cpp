#include "geometry/true_type_font.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace povtrace {

namespace {

// Flags of a simple glyph's points.
constexpr std::uint8_t kOnCurve = 0x01, kXShort = 0x02, kYShort = 0x04, kRepeat = 0x08;
constexpr std::uint8_t kXSameOrPositive = 0x10, kYSameOrPositive = 0x20;

// Flags of a composite glyph's components.
constexpr std::uint16_t kArgumentsAreWords = 0x0001, kArgumentsAreOffsets = 0x0002, kHasScale = 0x0008,
                        kMoreComponents = 0x0020, kHasXYScale = 0x0040, kHasTwoByTwo = 0x0080,
                        kUseMyMetrics = 0x0200;

// Coverage bits of a kern subtable.
constexpr std::uint16_t kKernHorizontal = 0x01, kKernMinimum = 0x02, kKernCrossStream = 0x04, kKernOverride = 0x08;

// Components nest; a font whose components refer to each other in a circle would never end.
constexpr int kMaxComponentDepth = 16;

// Big-endian reads at a position that advances, each checked against the end of the file.
class Reader {
public:
    Reader(const std::vector<std::uint8_t>& bytes, std::size_t at) : bytes_(bytes), at_(at) {}
    std::size_t at() const { return at_; }
    void seek(std::size_t at) { at_ = at; }
    void skip(std::size_t n) { at_ += n; }
    std::uint8_t u8() {
        need(1);
        return bytes_[at_++];
    }
    std::uint16_t u16() {
        need(2);
        const std::uint16_t v = std::uint16_t(bytes_[at_] << 8 | bytes_[at_ + 1]);
        at_ += 2;
        return v;
    }
    std::int16_t s16() { return std::int16_t(u16()); }
    std::uint32_t u32() {
        const std::uint32_t high = u16();
        return high << 16 | u16();
    }

private:
    void need(std::size_t n) const {
        if (at_ > bytes_.size() || bytes_.size() - at_ < n) throw FontError("the file ends inside a table");
    }
    const std::vector<std::uint8_t>& bytes_;
    std::size_t at_;
};

bool tagIs(const std::vector<std::uint8_t>& bytes, std::size_t at, const char* tag) {
    return at + 4 <= bytes.size() && std::memcmp(&bytes[at], tag, 4) == 0;
}

// A coordinate of a composite's component, in ems, stored in a font-unit field: C's conversion,
// towards zero.
std::int16_t truncatedToShort(double v) { return std::int16_t(std::clamp(std::trunc(v), -32768.0, 32767.0)); }

}  // namespace

// A glyph as glyf stores it, its points already in ems.
struct TrueTypeFont::Outline {
    int contourCount = 0;
    std::int16_t xMin = 0, yMin = 0, xMax = 0, yMax = 0;
    std::vector<std::uint16_t> endPoints;
    std::vector<std::uint8_t> flags;
    std::vector<glm::dvec2> points;
    std::uint16_t metricsIndex = 0;
};

std::shared_ptr<const TrueTypeFont> TrueTypeFont::load(const std::string& path, FontCharset charset) {
    static std::mutex mutex;
    static std::map<std::pair<std::string, FontCharset>, std::shared_ptr<const TrueTypeFont>> fonts;
    const std::lock_guard lock(mutex);
    auto& font = fonts[{path, charset}];
    if (!font) {
        std::ifstream file(path, std::ios::binary);
        if (!file) throw FontError("cannot open the file");
        std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        font = std::make_shared<const TrueTypeFont>(std::move(bytes), charset);
    }
    return font;
}

TrueTypeFont::TrueTypeFont(std::vector<std::uint8_t> bytes, FontCharset charset) : bytes_(std::move(bytes)) {
    readTables(charset);
}

void TrueTypeFont::readTables(FontCharset charset) {
    Reader in(bytes_, 0);
    // A collection (ttcf) stands for its first font.
    if (tagIs(bytes_, 0, "ttcf")) {
        in.skip(8);
        in.seek(in.u32());
    }
    in.skip(4);  // version
    const int tableCount = in.u16();
    in.skip(6);
    std::size_t cmap = 0, head = 0, loca = 0, maxp = 0, kern = 0, hhea = 0, hmtx = 0;
    const struct {
        const char* tag;
        std::size_t* offset;
    } wanted[] = {{"cmap", &cmap}, {"glyf", &glyf_}, {"head", &head}, {"loca", &loca},
                  {"maxp", &maxp}, {"kern", &kern},  {"hhea", &hhea}, {"hmtx", &hmtx}};
    // POV-Ray looks at the first 40 tables only.
    for (int i = 0; i < std::min(tableCount, 40); ++i) {
        const std::size_t entry = in.at();
        in.skip(8);
        const std::uint32_t offset = in.u32();
        in.skip(4);
        for (const auto& w : wanted)
            if (tagIs(bytes_, entry, w.tag)) *w.offset = offset;
    }
    for (const auto& w : wanted)
        if (*w.offset == 0 && std::strcmp(w.tag, "kern") != 0)
            throw FontError(std::string("the font has no '") + w.tag + "' table");

    in.seek(head + 12);
    if (in.u32() != 0x5F0F3CF5) throw FontError("the 'head' table has the wrong magic number");
    in.skip(2);
    unitsPerEm_ = in.u16();
    in.seek(head + 50);
    const int locaFormat = in.s16();
    if ((locaFormat != 0 && locaFormat != 1) || unitsPerEm_ < 16 || unitsPerEm_ > 16384)
        throw FontError("the 'head' table is not valid");

    in.seek(maxp + 4);
    const int glyphCount = in.u16();
    if (glyphCount == 0) throw FontError("the font has no glyphs");
    in.seek(loca);
    loca_.resize(glyphCount);
    for (std::uint32_t& offset : loca_) offset = locaFormat == 0 ? std::uint32_t(in.u16()) << 1 : in.u32();

    in.seek(hhea + 34);
    const int metricCount = in.u16();
    if (metricCount == 0 || metricCount > glyphCount) throw FontError("the 'hhea' table is not valid");
    // Glyphs past the last full metric keep its advance and have a side bearing of their own.
    in.seek(hmtx);
    hmtx_.resize(glyphCount);
    for (int i = 0; i < glyphCount; ++i) {
        hmtx_[i].advanceWidth = i < metricCount ? in.u16() : hmtx_[metricCount - 1].advanceWidth;
        hmtx_[i].leftSideBearing = in.s16();
    }

    if (kern != 0) {
        in.seek(kern + 2);
        kern_.resize(in.u16());
        for (KernSubtable& table : kern_) {
            const std::size_t start = in.at();
            in.skip(2);
            const std::uint16_t length = in.u16();
            table.coverage = in.u16();
            if (table.coverage >> 8 == 0) {
                table.pairs.resize(in.u16());
                in.skip(6);
                for (KernPair& pair : table.pairs) pair = {in.u16(), in.u16(), in.s16()};
            } else {
                // Only format 0 is understood; the others are stepped over.
                in.seek(start + length);
            }
        }
    }
    readCharacterMap(cmap, charset);
}

void TrueTypeFont::readCharacterMap(std::size_t cmap, FontCharset charset) {
    // Platforms in order of preference: 1 Macintosh, 3 Microsoft, 0 Unicode (the last entry, 3 again,
    // finds nothing new: the encoding IDs POV-Ray lists are never compared).
    static constexpr int kAsciiOrder[] = {1, 3, 0, 3}, kUtf8Order[] = {0, 3, 1, 3};
    const int* order = charset == FontCharset::Ascii ? kAsciiOrder : kUtf8Order;
    Reader in(bytes_, cmap + 2);
    const int tableCount = in.u16();
    const std::size_t entries = in.at();
    for (int k = 0; k < 4 && cmap_.format < 0; ++k) {
        in.seek(entries);
        for (int i = 0; i < tableCount; ++i) {
            const int platform = in.u16();
            in.skip(2);
            const std::uint32_t offset = in.u32();
            if (platform != order[k]) continue;
            Reader table(bytes_, cmap + offset);
            const int format = table.u16();
            if (format != 0 && format != 4 && format != 6) continue;
            cmap_.format = format;
            cmap_.data = cmap + offset + 6;
            break;
        }
    }
    if (cmap_.format != 4) return;
    Reader segments(bytes_, cmap_.data);
    const int count = segments.u16() >> 1;
    segments.skip(6);
    auto readArray = [&](std::vector<std::uint16_t>& array) {
        array.resize(count);
        for (std::uint16_t& v : array) v = segments.u16();
    };
    readArray(cmap_.endCode);
    segments.skip(2);
    readArray(cmap_.startCode);
    readArray(cmap_.idDelta);
    cmap_.idRangeOffsetAt = segments.at();
    readArray(cmap_.idRangeOffset);
}

std::uint16_t TrueTypeFont::glyphIndex(char32_t character) const {
    switch (cmap_.format) {
    case 0: {
        // A byte per character, and no check that the character is below 256.
        Reader in(bytes_, cmap_.data + character);
        return in.u8();
    }
    case 6: {
        Reader in(bytes_, cmap_.data);
        const std::uint32_t first = in.u16(), count = in.u16();
        if (character < first || character >= first + count) return 0;
        in.skip(2 * (character - first));
        return in.u16();
    }
    case 4: {
        // Symbol fonts put their characters at U+F000 and up: a character below 256 that is not
        // found is looked for there.
        for (std::uint32_t c = character;; c += 0xF000) {
            std::uint32_t index = 0;
            for (std::size_t i = 0; i < cmap_.endCode.size(); ++i) {
                if (c > cmap_.endCode[i]) continue;
                if (c >= cmap_.startCode[i]) {
                    if (cmap_.idRangeOffset[i] == 0) {
                        index = c + cmap_.idDelta[i];
                    } else {
                        Reader in(bytes_, cmap_.idRangeOffsetAt + 2 * i + cmap_.idRangeOffset[i] +
                                              2 * (c - cmap_.startCode[i]));
                        index = in.u16();
                        if (index != 0) index += cmap_.idDelta[i];
                    }
                }
                break;
            }
            if (index != 0 || c >= 0x100) return std::uint16_t(index);
        }
    }
    default: return 0;
    }
}

TrueTypeFont::HorizontalMetric TrueTypeFont::metric(std::uint16_t glyphIndex) const {
    if (glyphIndex >= hmtx_.size()) throw FontError("glyph " + std::to_string(glyphIndex) + " has no metrics");
    return hmtx_[glyphIndex];
}

glm::ivec2 TrueTypeFont::kerning(std::uint16_t left, std::uint16_t right) const {
    std::int16_t along = 0, across = 0;
    std::int16_t minimumAlong = std::int16_t(-unitsPerEm_), minimumAcross = minimumAlong;
    for (const KernSubtable& table : kern_) {
        const std::uint16_t coverage = kern_.front().coverage;
        if (!(coverage & kKernHorizontal)) continue;
        // Pairs are sorted by their left glyph.
        for (const KernPair& pair : table.pairs) {
            if (pair.left > left) break;
            if (pair.left != left || pair.right != right) continue;
            const bool crossStream = coverage & kKernCrossStream;
            if (coverage & kKernMinimum) {
                (crossStream ? minimumAcross : minimumAlong) = pair.value;
            } else if (crossStream) {
                across = pair.value == -32768         ? std::int16_t(0)
                         : coverage & kKernOverride ? pair.value
                                                    : std::int16_t(across + pair.value);
            } else {
                along = coverage & kKernOverride ? pair.value : std::int16_t(along + pair.value);
            }
            break;
        }
    }
    return {std::max(along, minimumAlong), std::max(across, minimumAcross)};
}

const Glyph& TrueTypeFont::glyph(char32_t character) const {
    const std::lock_guard lock(mutex_);
    if (auto found = byCharacter_.find(character); found != byCharacter_.end()) return *found->second;
    const std::uint16_t index = glyphIndex(character);
    auto& slot = byIndex_[index];
    if (!slot) slot = std::make_unique<Glyph>(readGlyph(index, character));
    byCharacter_[character] = slot.get();
    return *slot;
}

Glyph TrueTypeFont::readGlyph(std::uint16_t index, char32_t character) const {
    const Outline outline = readOutline(index, character, 0);
    Glyph glyph;
    glyph.index = index;
    glyph.metricsIndex = outline.metricsIndex;
    glyph.xMin = outline.xMin, glyph.yMin = outline.yMin, glyph.xMax = outline.xMax, glyph.yMax = outline.yMax;
    std::size_t first = 0;
    for (int c = 0; c < outline.contourCount; ++c) {
        const std::size_t end = std::size_t(outline.endPoints[c]) + 1;
        if (end <= first || end > outline.points.size()) throw FontError("glyph " + std::to_string(index) + " has a bad contour");
        GlyphContour contour;
        for (std::size_t i = first; i <= end; ++i) {
            const std::size_t k = i == end ? first : i;
            contour.points.push_back(outline.points[k]);
            contour.onCurve.push_back(outline.flags[k] & kOnCurve);
        }
        glyph.contours.push_back(std::move(contour));
        first = end;
    }
    return glyph;
}

TrueTypeFont::Outline TrueTypeFont::readOutline(std::uint16_t index, char32_t character, int depth) const {
    if (depth > kMaxComponentDepth) throw FontError("glyph " + std::to_string(index) + " has components nested too deep");
    Outline outline;
    outline.metricsIndex = index;
    // The space character has no outline, whatever its glyph holds.
    if (character == U' ') return outline;
    if (index >= loca_.size()) throw FontError("glyph " + std::to_string(index) + " is not in the font");
    Reader in(bytes_, glyf_ + loca_[index]);
    const int contourCount = in.s16();
    outline.xMin = in.s16(), outline.yMin = in.s16(), outline.xMax = in.s16(), outline.yMax = in.s16();
    const double em = unitsPerEm_;

    if (contourCount > 0) {
        outline.contourCount = contourCount;
        outline.endPoints.resize(contourCount);
        for (std::uint16_t& end : outline.endPoints) end = in.u16();
        in.skip(in.u16());  // instructions
        const std::size_t n = std::size_t(outline.endPoints.back()) + 1;
        outline.flags.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            outline.flags[i] = in.u8();
            if (outline.flags[i] & kRepeat)
                for (int repeat = in.u8(); repeat > 0; --repeat, ++i)
                    if (i + 1 < n) outline.flags[i + 1] = outline.flags[i];
        }
        outline.points.resize(n);
        // Each coordinate is a change from the previous one, summed in a 16-bit field; the box
        // widens to take in every point.
        auto readCoordinates = [&](std::uint8_t shortFlag, std::uint8_t sameOrPositive, int axis, std::int16_t& low,
                                   std::int16_t& high) {
            std::int16_t coordinate = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const std::uint8_t flag = outline.flags[i];
                if (flag & shortFlag) {
                    const int delta = in.u8();
                    coordinate = std::int16_t(flag & sameOrPositive ? coordinate + delta : coordinate - delta);
                } else if (!(flag & sameOrPositive)) {
                    coordinate = std::int16_t(coordinate + in.s16());
                }
                high = std::max(high, coordinate);
                low = std::min(low, coordinate);
                outline.points[i][axis] = coordinate / em;
            }
        };
        readCoordinates(kXShort, kXSameOrPositive, 0, outline.xMin, outline.xMax);
        readCoordinates(kYShort, kYSameOrPositive, 1, outline.yMin, outline.yMax);
        return outline;
    }
    if (contourCount == 0) return outline;

    // A composite: its components' outlines, each moved (and perhaps scaled), one after the other.
    std::uint16_t flags;
    do {
        flags = in.u16();
        const std::uint16_t component = in.u16();
        int argument1, argument2;
        if (flags & kArgumentsAreWords) {
            argument1 = in.s16();
            argument2 = in.s16();
        } else {
            // Two bytes, taken as unsigned (the format has them signed).
            argument1 = in.u8();
            argument2 = in.u8();
        }
        double xx = 1, xy = 0, yx = 0, yy = 1;
        if (flags & kHasScale) {
            xx = yy = in.s16() / 16384.0;
        } else if (flags & kHasXYScale) {
            xx = in.s16() / 16384.0;
            yy = in.s16() / 16384.0;
        } else if (flags & kHasTwoByTwo) {
            xx = in.s16() / 16384.0;
            xy = in.s16() / 16384.0;
            yx = in.s16() / 16384.0;
            yy = in.s16() / 16384.0;
        }
        // Components placed by matching points are left out, as POV-Ray does.
        if (!(flags & kArgumentsAreOffsets)) continue;
        const glm::dvec2 offset(argument1 / em, argument2 / em);
        if (flags & kUseMyMetrics) outline.metricsIndex = component;
        const Outline part = readOutline(component, character, depth + 1);
        if (part.contourCount == 0) continue;
        const std::size_t base = outline.points.size();
        for (const std::uint16_t end : part.endPoints) outline.endPoints.push_back(std::uint16_t(end + base));
        outline.contourCount += part.contourCount;
        for (std::size_t i = 0; i < part.points.size(); ++i) {
            const glm::dvec2& p = part.points[i];
            const glm::dvec2 q(xx * p.x + xy * p.y + offset.x, yx * p.x + yy * p.y + offset.y);
            outline.flags.push_back(part.flags[i]);
            outline.points.push_back(q);
            if (q.x < outline.xMin) outline.xMin = truncatedToShort(q.x);
            if (q.x > outline.xMax) outline.xMax = truncatedToShort(q.x);
            if (q.y < outline.yMin) outline.yMin = truncatedToShort(q.y);
            if (q.y > outline.yMax) outline.yMax = truncatedToShort(q.y);
        }
    } while (flags & kMoreComponents);
    return outline;
}

}  // namespace povtrace
