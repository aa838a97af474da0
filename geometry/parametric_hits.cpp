#include "geometry/parametric_hits.h"

#include "geometry/container.h"
#include "scene/function.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace povtrace {

namespace {

// POV-Ray's EPSILON: a direction component this small runs parallel to the axis's slab.
constexpr double kParallel = 1e-10;
// POV-Ray stops numbering pieces here; deeper pieces all share the number (and are never tabulated).
constexpr int kLastPieceNumber = 10000000;
// Pieces waiting to be searched: one per level of splitting, and every level halves the piece.
constexpr int kMostPendingPieces = 128;

struct Range {
    double low, high;
};

// A piece of the (u, v) rectangle and its number in the table's heap order.
struct Piece {
    glm::dvec2 low, high;
    int number;
};

const FunctionContext& contextOf(const Parametric& parametric) {
    static const FunctionContext defaults;
    return parametric.context ? *parametric.context : defaults;
}

// Bounds on a function along a stretch `length` long, known at its two ends, whose slope is at most
// maxGradient: it may rise above the higher end, and fall below the lower, by as much as the slope
// allows it to go and come back. The arithmetic is POV-Ray's, so that the bounds round alike.
Range endsSpread(double length, double a, double b, double maxGradient) {
    const double rise = std::abs(a - b);
    const double slack = std::max(0.0, maxGradient * (length - rise / maxGradient) / 2);
    return {std::min(a, b) - slack, std::max(a, b) + slack};
}

// Bounds on one function over a piece, from its corners. POV-Ray lowers every value by the accuracy
// first (it passes the accuracy where a threshold would go), so the bounds here are lowered too.
Range rangeOver(const Function& f, const FunctionContext& context, double accuracy, const glm::dvec2& low,
                const glm::dvec2& high, double maxGradient) {
    const auto at = [&](double u, double v) { return f(u, v, 0.0, context) - accuracy; };
    const double lowLow = at(low.x, low.y), lowHigh = at(low.x, high.y);
    const double highLow = at(high.x, low.y), highHigh = at(high.x, high.y);
    // Along the two edges of constant u, then across between the edges' own bounds.
    const Range lowEdge = endsSpread(high.y - low.y, lowLow, lowHigh, maxGradient);
    const Range highEdge = endsSpread(high.y - low.y, highLow, highHigh, maxGradient);
    return {endsSpread(high.x - low.x, lowEdge.low, highEdge.low, maxGradient).low,
            endsSpread(high.x - low.x, lowEdge.high, highEdge.high, maxGradient).high};
}

// The table's pieces split as the search splits them: across the longer side, u when they tie.
int splitAxis(const glm::dvec2& low, const glm::dvec2& high) {
    return high.y - low.y > high.x - low.x ? 1 : 0;
}

void tabulate(const Parametric& parametric, const FunctionContext& context, ParametricTable& table, int number,
              const glm::dvec2& low, const glm::dvec2& high) {
    const int firstLeaf = 1 << (table.depth - 1);
    if (number >= firstLeaf) {
        for (int axis = 0; axis < 3; ++axis) {
            if (table.low[axis].empty()) continue;
            const Range r = rangeOver(*parametric.functions[axis], context, parametric.accuracy, low, high,
                                      parametric.maxGradient);
            table.low[axis][number] = r.low;
            table.high[axis][number] = r.high;
        }
        return;
    }
    const int axis = splitAxis(low, high);
    glm::dvec2 middleHigh = high, middleLow = low;
    middleHigh[axis] = middleLow[axis] = (low[axis] + high[axis]) / 2.0;
    tabulate(parametric, context, table, 2 * number, low, middleHigh);
    tabulate(parametric, context, table, 2 * number + 1, middleLow, high);
    for (int a = 0; a < 3; ++a) {
        if (table.low[a].empty()) continue;
        table.low[a][number] = std::min(table.low[a][2 * number], table.low[a][2 * number + 1]);
        table.high[a][number] = std::max(table.high[a][2 * number], table.high[a][2 * number + 1]);
    }
}

// The outward direction at (u, v): the cross product of the surface's steps `accuracy` long in u and
// in v, taken at the low corner of the piece the crossing was found in, as POV-Ray takes it.
glm::dvec3 normalAt(const Parametric& parametric, const glm::dvec2& uv) {
    const FunctionContext& context = contextOf(parametric);
    const auto point = [&](double u, double v) {
        return glm::dvec3((*parametric.functions[0])(u, v, 0.0, context), (*parametric.functions[1])(u, v, 0.0, context),
                          (*parametric.functions[2])(u, v, 0.0, context));
    };
    const glm::dvec3 here = point(uv.x, uv.y);
    const glm::dvec3 alongU = point(uv.x + parametric.accuracy, uv.y) - here;
    const glm::dvec3 alongV = point(uv.x, uv.y + parametric.accuracy) - here;
    const glm::dvec3 n = glm::cross(alongU, alongV);
    return n == glm::dvec3(0.0) ? glm::dvec3(0, 0, 1) : n;
}

}  // namespace

bool parametricDrawable(const Parametric& parametric) {
    return std::all_of(parametric.functions.begin(), parametric.functions.end(),
                       [](const auto& f) { return f && f->supported(); });
}

std::shared_ptr<const ParametricTable> tabulateParametric(const Parametric& parametric,
                                                          const FunctionContext& context) {
    if (parametric.precomputeDepth < 1 || !parametricDrawable(parametric)) return nullptr;
    auto table = std::make_shared<ParametricTable>();
    table->depth = parametric.precomputeDepth;
    const std::array<bool, 3> wanted = {parametric.precomputeX, parametric.precomputeY, parametric.precomputeZ};
    const std::size_t pieces = std::size_t(1) << table->depth;
    for (int axis = 0; axis < 3; ++axis) {
        if (!wanted[axis]) continue;
        table->low[axis].assign(pieces, 0.0);
        table->high[axis].assign(pieces, 0.0);
    }
    tabulate(parametric, context, *table, 1, parametric.uvMin, parametric.uvMax);
    return table;
}

void parametricHits(const Parametric& parametric, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    ContainerSpan span;
    if (!containerSpan(parametric.containedBy, ray, span)) return;
    const double accuracy = parametric.accuracy;
    // A span of no length is a ray that starts on the container; from there on it is all inside.
    // The first few accuracies are skipped so that a ray leaving the surface does not find it again.
    const double nearest = (span.entry == span.exit ? 0.0 : span.entry) + 4 * accuracy;
    const double farthest = span.exit;
    if (nearest > farthest) return;

    const FunctionContext& context = contextOf(parametric);
    const ParametricTable* table = parametric.table.get();
    const auto tabulatedBelow = [&](int axis) {
        return table && !table->low[axis].empty() ? 1 << table->depth : 0;
    };
    const std::array<int, 3> tabulated = {tabulatedBelow(0), tabulatedBelow(1), tabulatedBelow(2)};

    std::array<Piece, kMostPendingPieces> pending;
    int count = 0;
    pending[count++] = {parametric.uvMin, parametric.uvMax, 1};
    double best = std::numeric_limits<double>::infinity();
    glm::dvec2 bestUv(0.0);
    while (count > 0) {
        Piece& piece = pending[count - 1];
        const int split = splitAxis(piece.low, piece.high);
        double size = piece.high[split] - piece.low[split];
        // The ray's stretch where it is inside all three slabs, the longest slab's length, and the
        // candidate distance: where the ray enters the last slab it crosses (POV-Ray's choice).
        double enter = -std::numeric_limits<double>::infinity(), leave = std::numeric_limits<double>::infinity();
        double longest = 0.0, candidate = std::numeric_limits<double>::infinity();
        bool missed = false;
        for (int axis = 0; axis < 3 && !missed; ++axis) {
            const Range r = piece.number < tabulated[axis]
                                ? Range{table->low[axis][piece.number], table->high[axis][piece.number]}
                                : rangeOver(*parametric.functions[axis], context, accuracy, piece.low, piece.high,
                                            parametric.maxGradient);
            const double o = ray.origin[axis], d = ray.direction[axis];
            if (std::abs(d) < kParallel) {
                missed = o < r.low || o > r.high;
                continue;
            }
            const double t0 = std::min((r.high - o) / d, (r.low - o) / d);
            const double t1 = std::max((r.high - o) / d, (r.low - o) / d);
            missed = t0 > farthest || t1 < nearest || t0 > best || t0 > leave || t1 < enter;
            enter = std::max(enter, t0);
            leave = std::min(leave, t1);
            longest = std::max(longest, t1 - t0);
            candidate = t0;
        }
        if (missed) {
            --count;
            continue;
        }
        size = std::min(size, longest);
        if (size < accuracy || count == kMostPendingPieces) {
            if (candidate < best && candidate > nearest) {
                best = candidate;
                bestUv = piece.low;
            }
            --count;
            continue;
        }
        // The lower half is searched first; the piece itself becomes the upper half.
        const int halves = std::min(2 * piece.number, kLastPieceNumber);
        const double middle = (piece.low[split] + piece.high[split]) / 2.0;
        Piece lower = piece;
        lower.high[split] = middle;
        lower.number = halves;
        piece.low[split] = middle;
        piece.number = halves + 1;
        pending[count++] = lower;
    }
    if (best < farthest && best > lo && best < hi) hits.push_back({best, normalAt(parametric, bestUv)});
}

}  // namespace povtrace
