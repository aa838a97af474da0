#include "geometry/text.h"

#include "geometry/kd_tree.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace povtrace {

namespace {

// POV-Ray's EPSILON, and the TrueType shape's own tolerances: the nearest a hit may be, the margin of
// a glyph's box in z, and the size below which a quadratic's leading coefficient counts as zero.
constexpr double kEpsilon = 1e-10;
constexpr double kNearestHit = 1e-6;
constexpr double kCoefficientLimit = 1e-20;

// Below this many glyphs testing each glyph's box is as quick as walking a tree.
constexpr std::size_t kFewGlyphs = 8;

// The roots in [low, high] of c0 s^2 + c1 s + c2 = 0, the one with the plus sign first, as POV-Ray's
// TrueType solver finds them: a discriminant below EPSILON has none (so a ray grazing an arc misses
// it).
int arcRoots(double c0, double c1, double c2, double low, double high, double roots[2]) {
    const double a = c0, b = -c1, c = c2;
    if (std::abs(a) < kCoefficientLimit) {
        if (std::abs(b) < kCoefficientLimit) return 0;
        const double q = c / b;
        if (q < low || q > high) return 0;
        roots[0] = q;
        return 1;
    }
    double d = b * b - 4.0 * a * c;
    if (d < kEpsilon) return 0;
    d = std::sqrt(d);
    const double twoA = 2.0 * a;
    int n = 0;
    for (const double q : {(b + d) / twoA, (b - d) / twoA})
        if (q >= low && q <= high) roots[n++] = q;
    return n;
}

// Whether the ray meets the box within (0, maxDistance).
bool meetsBox(const Ray& ray, const glm::dvec3& inverseDirection, const BoundingBox& box, double maxDistance) {
    double tNear = 0, tFar = maxDistance;
    for (int axis = 0; axis < 3; ++axis) {
        double t1 = (box.minimum[axis] - ray.origin[axis]) * inverseDirection[axis];
        double t2 = (box.maximum[axis] - ray.origin[axis]) * inverseDirection[axis];
        // A direction of zero along the axis gives NaN only for an origin on a face: then it meets.
        if (std::isnan(t1) || std::isnan(t2)) continue;
        if (t1 > t2) std::swap(t1, t2);
        tNear = std::max(tNear, t1);
        tFar = std::min(tFar, t2);
        if (tNear > tFar) return false;
    }
    return true;
}

// Walls are met only where the ray runs between z = 0 and z = thickness, and ahead: the box of that
// stretch of the ray's trace in the plane (unbounded for a ray along the plane), or false if there
// is no such stretch. A margin covers the rounding of the hits' z.
bool wallReach(const glm::dvec3& p, const glm::dvec3& d, double thickness, double tNear, double tFar, glm::dvec2& lo,
               glm::dvec2& hi) {
    lo = glm::dvec2(-INFINITY), hi = glm::dvec2(INFINITY);
    if (d.z != 0) {
        double t0 = -p.z / d.z, t1 = (thickness - p.z) / d.z;
        if (t0 > t1) std::swap(t0, t1);
        const double slack = 1e-9 * (std::abs(t0) + std::abs(t1)) + 1e-12;
        tNear = std::max(tNear, t0 - slack), tFar = std::min(tFar, t1 + slack);
    } else if (p.z < 0 || p.z > thickness) {
        return false;
    }
    if (tNear > tFar) return false;
    if (std::isfinite(tFar)) {
        const glm::dvec2 from(p.x + tNear * d.x, p.y + tNear * d.y), to(p.x + tFar * d.x, p.y + tFar * d.y);
        const glm::dvec2 margin = 1e-9 * (glm::abs(from) + glm::abs(to)) + 1e-12;
        lo = glm::min(from, to) - margin, hi = glm::max(from, to) + margin;
    }
    return true;
}

// A glyph's hits: its caps (z = 0 facing -z, z = thickness facing +z) where the point is inside the
// outline, and its walls, the outline swept along z. `p` is in the glyph's own space. The walls'
// normals are POV-Ray's: the outline's direction turned a quarter clockwise, which faces out of a
// counter-clockwise contour (TrueType's outer contours run clockwise, so theirs face in).
void glyphHits(const GlyphShape& shape, const glm::dvec3& p, const glm::dvec3& d, double thickness, double lo, double hi,
               std::vector<LocalHit>& hits) {
    auto add = [&](double t, const glm::dvec3& normal) {
        if (t > kNearestHit && t > lo && t < hi) hits.push_back({t, normal});
    };
    if (std::abs(d.z) >= kEpsilon) {
        double t = -p.z / d.z;
        if (insideGlyph(shape, p.x + t * d.x, p.y + t * d.y)) add(t, {0, 0, -1});
        t += thickness / d.z;
        if (insideGlyph(shape, p.x + t * d.x, p.y + t * d.y)) add(t, {0, 0, 1});
    }
    // Parallel to the walls, the ray meets none of them.
    const bool alongX = std::abs(d.x) >= kEpsilon;
    if (!alongX && std::abs(d.y) < kEpsilon) return;
    // The ray's trace in the plane: a x + b y + c = 0.
    const double a = d.y, b = -d.x, c = p.y * d.x - p.x * d.y;
    auto addWall = [&](double t, double nx, double ny) {
        const double z = p.z + t * d.z;
        if (z >= 0 && z <= thickness) add(t, {nx, ny, 0});
    };
    glm::dvec2 reachLo, reachHi;
    if (!wallReach(p, d, thickness, std::max(lo, kNearestHit), hi, reachLo, reachHi)) return;
    for (const GlyphSegment& s : shape.segments) {
        if (s.hi.x < reachLo.x || s.lo.x > reachHi.x || s.hi.y < reachLo.y || s.lo.y > reachHi.y) continue;
        const double x0 = s.p0.x, y0 = s.p0.y, x1 = s.p1.x, y1 = s.p1.y;
        if (!s.curve) {
            const double dx = x1 - x0, dy = y1 - y0;
            const double denominator = dy * d.x - dx * d.y;
            if (std::abs(denominator) < kEpsilon) continue;
            const double u = (d.x * (p.y - y0) - d.y * (p.x - x0)) / denominator;
            if (u < 0.0 || u > 1.0) continue;
            const double t = alongX ? ((x0 + u * dx) - p.x) / d.x : ((y0 + u * dy) - p.y) / d.y;
            addWall(t, dy, -dx);
            continue;
        }
        const double x2 = s.p2.x, y2 = s.p2.y;
        const double xt2 = x0 - 2.0 * x1 + x2, xt1 = 2.0 * (x1 - x0), xt0 = x0;
        const double yt2 = y0 - 2.0 * y1 + y2, yt1 = 2.0 * (y1 - y0), yt0 = y0;
        double roots[2];
        const int n = arcRoots(a * xt2 + b * yt2, a * xt1 + b * yt1, a * xt0 + b * yt0 + c, 0.0, 1.0, roots);
        for (int i = 0; i < n; ++i) {
            const double u = roots[i];
            const double t = alongX ? ((u * u * xt2 + u * xt1 + xt0) - p.x) / d.x : ((u * u * yt2 + u * yt1 + yt0) - p.y) / d.y;
            addWall(t, 2.0 * yt2 * u + yt1, -2.0 * xt2 * u - xt1);
        }
    }
}

// The placed glyphs a ray may meet, each offered to `visit` once.
template <typename Visit>
void forEachGlyphOnRay(const TextLayout& layout, const Ray& ray, double maxDistance, Visit&& visit) {
    if (layout.tree) {
        double limit = maxDistance;
        layout.tree->forEachCandidate(ray, limit, [&](std::uint32_t i, double&) {
            visit(layout.glyphs[i]);
            return true;
        });
        return;
    }
    const glm::dvec3 inverse = 1.0 / ray.direction;
    for (const PlacedGlyph& glyph : layout.glyphs)
        if (meetsBox(ray, inverse, glyph.reach, maxDistance)) visit(glyph);
}

// A box as POV-Ray keeps one: a single-precision corner and size.
struct SinglePrecisionBox {
    glm::vec3 corner, size;
    static SinglePrecisionBox fromMinMax(const glm::dvec3& lo, const glm::dvec3& hi) {
        return {glm::vec3(lo), glm::vec3(hi - lo)};
    }
    glm::dvec3 lo() const { return glm::dvec3(corner); }
    glm::dvec3 hi() const { return glm::dvec3(corner) + glm::dvec3(size); }
    // The box around the eight corners moved.
    SinglePrecisionBox moved(const Transform& t) const {
        glm::dvec3 lo(INFINITY), hi(-INFINITY);
        for (int i = 0; i < 8; ++i) {
            glm::dvec3 p = glm::dvec3(corner);
            for (int axis = 0; axis < 3; ++axis)
                if (i & (1 << axis)) p[axis] += double(size[axis]);
            p = t.point(p);
            lo = glm::min(lo, p), hi = glm::max(hi, p);
        }
        return fromMinMax(lo, hi);
    }
};

}  // namespace

Transform textTurn() { return Transform::rotation(glm::dvec3(0.001)); }

BoundingBox textBounds(const TextLayout& layout, const Transform& transform) {
    if (layout.characterBoxes.empty()) return {glm::dvec3(INFINITY), glm::dvec3(-INFINITY)};
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const CharacterBox& c : layout.characterBoxes) {
        // The glyph's own box, then boxed again where the character is placed.
        const SinglePrecisionBox box = SinglePrecisionBox::fromMinMax(c.box.minimum, c.box.maximum)
                                           .moved(Transform::translation(glm::dvec3(c.offset, 0.0)));
        lo = glm::min(lo, box.lo()), hi = glm::max(hi, box.hi());
    }
    const Transform turn = textTurn();
    const SinglePrecisionBox box = SinglePrecisionBox::fromMinMax(lo, hi).moved(turn).moved(turn.inverted().then(transform));
    return {box.lo(), box.hi()};
}

GlyphShape glyphShape(const Glyph& glyph) {
    GlyphShape shape;
    bool first = true;
    auto include = [&](const glm::dvec2& q) {
        shape.lo = first ? q : glm::min(shape.lo, q);
        shape.hi = first ? q : glm::max(shape.hi, q);
        first = false;
    };
    // POV-Ray starts each contour at its first point, as if it lay on the curve, and takes two control
    // points in a row to have the on-curve point half way between them.
    for (const GlyphContour& contour : glyph.contours) {
        const std::vector<glm::dvec2>& q = contour.points;
        const std::size_t last = q.size() - 1;
        glm::dvec2 from = q[0];
        include(from);
        for (std::size_t j = 1; j <= last; ++j) {
            include(q[j]);
            if (contour.onCurve[j]) {
                // After an arc that ends on this very point the line has no length: no hit, no crossing.
                if (q[j] != from) shape.segments.push_back({from, q[j], q[j], false});
                from = q[j];
                continue;
            }
            glm::dvec2 to = q[0];
            if (j < last) {
                to = q[j + 1];
                if (!contour.onCurve[j + 1]) to = 0.5 * (q[j] + to);
            }
            shape.segments.push_back({from, q[j], to, true});
            from = to;
        }
    }
    for (GlyphSegment& s : shape.segments) {
        s.lo = glm::min(s.p0, glm::min(s.p1, s.p2));
        s.hi = glm::max(s.p0, glm::max(s.p1, s.p2));
    }
    return shape;
}

bool insideGlyph(const GlyphShape& shape, double x, double y) {
    // Beyond the outline's box above, below or to the right, no piece crosses the ray towards +x.
    if (shape.segments.empty() || y > shape.hi.y || y < shape.lo.y || x > shape.hi.x + 1e-9) return false;
    int crossings = 0;
    for (const GlyphSegment& s : shape.segments) {
        // A piece wholly above, below or left of the point does not cross the line towards +x.
        if (y < s.lo.y || y > s.hi.y || x > s.hi.x + 1e-9) continue;
        const double x0 = s.p0.x, y0 = s.p0.y, x1 = s.p1.x, y1 = s.p1.y;
        if (!s.curve) {
            if (y0 == y1 || (y0 < y) == (y1 < y)) continue;
            const bool rightOf0 = x0 > x, rightOf1 = x1 > x;
            if (rightOf0 && rightOf1) {
                ++crossings;
            } else if (rightOf0 || rightOf1) {
                const double m = (y1 - y0) / (x1 - x0);
                const double b = (y1 - y) - m * (x1 - x);
                if (b / m < kEpsilon) ++crossings;
            }
            continue;
        }
        const double x2 = s.p2.x, y2 = s.p2.y;
        if ((y0 < y && y1 < y && y2 < y) || (y0 > y && y1 > y && y2 > y)) continue;
        double roots[2];
        int n = arcRoots(y0 - 2.0 * y1 + y2, 2.0 * (y1 - y0), y0 - y, 0.0, 1.0, roots);
        // A root at an end of the arc counts only where the arc reaches y on that side.
        for (int i = 0; i < n;) {
            const bool drop = roots[i] <= kEpsilon            ? (y <= y0 && y < y1) || (y >= y0 && y > y1)
                              : roots[i] >= 1.0 - kEpsilon ? (y < y2 && y < y1) || (y > y2 && y > y1)
                                                           : false;
            if (!drop) {
                ++i;
                continue;
            }
            --n;
            if (n > i) roots[i] = roots[i + 1];
        }
        const double xt2 = x0 - 2.0 * x1 + x2, xt1 = 2.0 * (x1 - x0), xt0 = x0;
        for (int i = 0; i < n; ++i)
            if ((xt2 * roots[i] + xt1) * roots[i] + xt0 > x) ++crossings;
    }
    return crossings & 1;
}

std::shared_ptr<const TextLayout> layoutText(const Text& text, FontCharset charset) {
    auto layout = std::make_shared<TextLayout>();
    layout->font = TrueTypeFont::load(text.fontPath, charset);
    layout->thickness = text.thickness;
    const TrueTypeFont& font = *layout->font;
    const double unit = 1.0 / font.unitsPerEm();
    std::map<const Glyph*, const GlyphShape*> shapes;
    // POV-Ray's pen: the first glyph's left edge goes to x = 0, and each glyph after it is placed at
    // the pen plus its left side bearing (less its box's left edge) plus the kerning with the glyph
    // before. `offset` moves the pen after every glyph; its z is not used.
    glm::dvec3 pen(0.0);
    std::uint16_t previous = 0;
    for (std::size_t i = 0; i < text.text.size(); ++i) {
        const Glyph& glyph = font.glyph(text.text[i]);
        const TrueTypeFont::HorizontalMetric metric = font.metric(glyph.metricsIndex);
        PlacedGlyph placed;
        if (i == 0) {
            placed.offset = {-glyph.xMin * unit, 0.0};
            pen.x = (metric.advanceWidth - metric.leftSideBearing) * unit;
        } else {
            const glm::ivec2 kern = font.kerning(previous, glyph.metricsIndex);
            placed.offset = {pen.x + double(metric.leftSideBearing - glyph.xMin + kern.x) * unit, pen.y + double(kern.y) * unit};
            pen.x += (metric.advanceWidth + kern.x) * unit;
        }
        pen += text.offset;
        previous = glyph.index;

        const GlyphShape*& shape = shapes[&glyph];
        if (!shape && !glyph.contours.empty()) {
            layout->shapes.push_back(std::make_unique<GlyphShape>(glyphShape(glyph)));
            shape = layout->shapes.back().get();
        }
        layout->characterBoxes.push_back({{{glyph.xMin * unit, glyph.yMin * unit, -kNearestHit},
                                           {glyph.xMax * unit, glyph.yMax * unit, text.thickness + kNearestHit}},
                                          placed.offset});
        if (!shape) continue;
        placed.shape = shape;
        // A margin for the rounding of the hit tests, which may find a hit a hair outside.
        const double zLow = std::min(0.0, text.thickness), zHigh = std::max(0.0, text.thickness);
        const glm::dvec2 lo = shape->lo + placed.offset, hi = shape->hi + placed.offset;
        const glm::dvec2 margin = 1e-9 * (glm::abs(lo) + glm::abs(hi)) + 1e-12;
        const double zMargin = 1e-9 * (zHigh - zLow) + 1e-12;
        placed.reach = {{lo.x - margin.x, lo.y - margin.y, zLow - zMargin}, {hi.x + margin.x, hi.y + margin.y, zHigh + zMargin}};
        layout->glyphs.push_back(placed);
    }
    if (layout->glyphs.size() > kFewGlyphs) {
        std::vector<BoundingBox> reaches;
        for (const PlacedGlyph& glyph : layout->glyphs) reaches.push_back(glyph.reach);
        layout->tree = std::make_shared<const KdTree>(reaches);
    }
    return layout;
}

void textHits(const Text& text, const Ray& ray, double minDistance, double maxDistance, std::vector<LocalHit>& hits) {
    if (!text.layout) return;
    const TextLayout& layout = *text.layout;
    forEachGlyphOnRay(layout, ray, maxDistance, [&](const PlacedGlyph& glyph) {
        const glm::dvec3 origin = ray.origin - glm::dvec3(glyph.offset, 0.0);
        glyphHits(*glyph.shape, origin, ray.direction, layout.thickness, minDistance, maxDistance, hits);
    });
}

bool textInside(const Text& text, const glm::dvec3& point) {
    if (!text.layout) return false;
    const TextLayout& layout = *text.layout;
    if (!(point.z >= 0.0 && point.z <= layout.thickness)) return false;
    return std::any_of(layout.glyphs.begin(), layout.glyphs.end(), [&](const PlacedGlyph& glyph) {
        return insideGlyph(*glyph.shape, point.x - glyph.offset.x, point.y - glyph.offset.y);
    });
}

}  // namespace povtrace
