#include "geometry/kd_tree.h"
#include "geometry/per_thread.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace povtrace {

namespace {

// A split that leaves one side empty cuts off empty space; it is favoured by this factor.
constexpr double kEmptyBonus = 0.8;

// Boxes are kept in single precision, rounded outwards, so that an event is 8 bytes.
struct FloatBox {
    float minimum[3], maximum[3];
};

float roundedDown(double v) {
    float f = float(v);
    return double(f) > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float roundedUp(double v) {
    float f = float(v);
    return double(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

double area(const FloatBox& b) {
    const double x = double(b.maximum[0]) - b.minimum[0], y = double(b.maximum[1]) - b.minimum[1],
                 z = double(b.maximum[2]) - b.minimum[2];
    return 2.0 * (x * y + y * z + z * x);
}

FloatBox overlap(const FloatBox& a, const FloatBox& b) {
    FloatBox r;
    for (int k = 0; k < 3; ++k) {
        r.minimum[k] = std::max(a.minimum[k], b.minimum[k]);
        r.maximum[k] = std::min(a.maximum[k], b.maximum[k]);
    }
    return r;
}

// Where an item's box begins or ends along one axis, or where it lies when flat along it. At one
// position ends sort before flat items before starts, as the sweep needs them.
enum class EventType : std::uint32_t { End = 0, Planar = 1, Start = 2 };

struct Event {
    float position;
    std::uint32_t typeAndItem;  // type in the top two bits
    Event(float p, EventType type, std::uint32_t item) : position(p), typeAndItem((std::uint32_t(type) << 30) | item) {}
    EventType type() const { return EventType(typeAndItem >> 30); }
    std::uint32_t item() const { return typeAndItem & 0x3fffffff; }
    bool operator<(const Event& o) const {
        return position < o.position || (position == o.position && typeAndItem < o.typeAndItem);
    }
};

// One sorted event list per axis.
using Events = std::array<std::vector<Event>, 3>;

void addEvents(const FloatBox& box, std::uint32_t item, Events& events) {
    for (int k = 0; k < 3; ++k) {
        if (box.minimum[k] == box.maximum[k]) {
            events[k].emplace_back(box.minimum[k], EventType::Planar, item);
        } else {
            events[k].emplace_back(box.minimum[k], EventType::Start, item);
            events[k].emplace_back(box.maximum[k], EventType::End, item);
        }
    }
}

struct Split {
    double cost = std::numeric_limits<double>::infinity();
    int axis = -1;
    float position = 0;
    bool planarLeft = false;  // items lying in the plane go to the lower side
};

// The heuristic's cost of splitting `voxel` at `position` on `axis` with the given item counts,
// the flat items put on the cheaper side.
inline void consider(const KdTree::Costs& costs, const FloatBox& voxel, double voxelArea, int axis, float position,
                     std::size_t left, std::size_t planar, std::size_t right, Split& best) {
    // A plane on the voxel's face separates nothing.
    if (position <= voxel.minimum[axis] || position >= voxel.maximum[axis]) return;
    // Each child's area: the face across the axis twice, and the rim round it times its length.
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const double widthA = double(voxel.maximum[a]) - voxel.minimum[a], widthB = double(voxel.maximum[b]) - voxel.minimum[b];
    const double face = widthA * widthB, rim = widthA + widthB;
    const double below = double(position) - voxel.minimum[axis], above = double(voxel.maximum[axis]) - position;
    const double pLeft = 2.0 * (face + rim * below) / voxelArea, pRight = 2.0 * (face + rim * above) / voxelArea;
    auto cost = [&](std::size_t nLeft, std::size_t nRight) {
        const double bonus = nLeft == 0 || nRight == 0 ? kEmptyBonus : 1.0;
        return bonus * (costs.traversal + costs.intersection * (pLeft * double(nLeft) + pRight * double(nRight)));
    };
    const double toLeft = cost(left + planar, right), toRight = cost(left, right + planar);
    const double c = std::min(toLeft, toRight);
    if (c < best.cost) best = {c, axis, position, toLeft <= toRight};
}

}  // namespace

// A part of the tree built on its own: node and item indices count from its own beginning, so
// that subtrees built side by side can be spliced one after the other.
struct KdTree::Subtree {
    std::vector<Node> nodes;
    std::vector<std::uint32_t> items;
    Shape shape;

    // Appends `part`, moving its indices past what is here already.
    void append(const Subtree& part) {
        const auto nodeBase = std::uint32_t(nodes.size()), itemBase = std::uint32_t(items.size());
        nodes.reserve(nodes.size() + part.nodes.size());
        for (Node node : part.nodes) {
            node.other += node.isLeaf() ? itemBase : nodeBase;
            nodes.push_back(node);
        }
        items.insert(items.end(), part.items.begin(), part.items.end());
        shape.leaves += part.shape.leaves;
        shape.emptyLeaves += part.shape.emptyLeaves;
        shape.references += part.shape.references;
        shape.depth = std::max(shape.depth, part.shape.depth);
    }
};

// The recursive build over per-node event lists. The two halves of a large node are built at once
// on different threads; the result does not depend on how many there are.
struct KdTree::Builder {
    enum Side : std::uint8_t { Both, LeftOnly, RightOnly };

    // Below this many items a node's halves are built one after the other: splicing would cost more
    // than the parallelism gains.
    static constexpr std::size_t kParallelItems = 4096;

    std::vector<FloatBox> boxes;
    KdTree::Costs costs;
    int maxDepth = 0;
    // Scratch space, one entry per item, for each thread: which side of the split an item lies on.
    // A thread uses it only between choosing a split and partitioning, never while it waits.
    tbb::enumerable_thread_specific<std::vector<std::uint8_t>> sides;

    Split bestSplit(const Events& events, std::size_t count, const FloatBox& voxel) const {
        Split best;
        const double voxelArea = area(voxel);
        if (!(voxelArea > 0)) return best;
        for (int k = 0; k < 3; ++k) {
            const std::vector<Event>& list = events[k];
            std::size_t left = 0, right = count;
            for (std::size_t i = 0; i < list.size();) {
                const float position = list[i].position;
                std::size_t ends = 0, planar = 0, starts = 0;
                for (; i < list.size() && list[i].position == position && list[i].type() == EventType::End; ++i) ++ends;
                for (; i < list.size() && list[i].position == position && list[i].type() == EventType::Planar; ++i) ++planar;
                for (; i < list.size() && list[i].position == position && list[i].type() == EventType::Start; ++i) ++starts;
                right -= planar + ends;
                consider(costs, voxel, voxelArea, k, position, left, planar, right, best);
                left += starts + planar;
            }
        }
        return best;
    }

    static void makeLeaf(const Events& events, Subtree& out) {
        Node leaf;
        leaf.other = std::uint32_t(out.items.size());
        // Each item once: its first event on the x axis is a start or a flat one.
        for (const Event& e : events[0])
            if (e.type() != EventType::End) out.items.push_back(e.item());
        std::sort(out.items.begin() + leaf.other, out.items.end());
        const std::uint32_t count = std::uint32_t(out.items.size()) - leaf.other;
        leaf.axisOrCount = 3 + 4 * count;
        out.nodes.push_back(leaf);
        ++out.shape.leaves;
        if (count == 0) ++out.shape.emptyLeaves;
        out.shape.references += count;
    }

    // Large nodes are split by binning instead: each axis cut into kBins slabs, the items' clipped
    // boxes counted by the slab they start and end in, the heuristic tried at every slab boundary.
    // No events to sort, and linear in the items; the exact sweep takes over below kBinnedItems,
    // where it has a few thousand items to sort and finds the exact best planes near the leaves.
    static constexpr std::size_t kBinnedItems = 4096;
    static constexpr int kBins = 64;

    void buildBinned(std::vector<std::uint32_t> items, const FloatBox& voxel, int depth, Subtree& out) {
        const std::size_t count = items.size();
        const Split split = count > kBinnedItems && depth < maxDepth ? binnedSplit(items, voxel) : Split{};
        if (split.axis < 0 || split.cost >= costs.intersection * double(count))
            return build(eventsOf(items, voxel), count, voxel, depth, out);
        out.shape.depth = std::max(out.shape.depth, depth);

        const int axis = split.axis;
        const auto [lowerVoxel, upperVoxel] = halves(voxel, split);
        // The sides as the exact partition gives them (see partition()).
        std::vector<std::uint32_t> lower, upper;
        for (const std::uint32_t item : items) {
            const FloatBox clipped = overlap(boxes[item], voxel);
            const float low = clipped.minimum[axis], high = clipped.maximum[axis];
            if (low == high) {
                (low < split.position || (low == split.position && split.planarLeft) ? lower : upper).push_back(item);
            } else {
                if (low < split.position) lower.push_back(item);
                if (high > split.position) upper.push_back(item);
            }
        }
        std::vector<std::uint32_t>().swap(items);

        addInner(split, true, out, [&](Subtree& into) { buildBinned(std::move(lower), lowerVoxel, depth + 1, into); },
                 [&](Subtree& into) { buildBinned(std::move(upper), upperVoxel, depth + 1, into); });
    }

    // The voxel's parts below and above the split plane.
    static std::pair<FloatBox, FloatBox> halves(const FloatBox& voxel, const Split& split) {
        FloatBox lower = voxel, upper = voxel;
        lower.maximum[split.axis] = split.position;
        upper.minimum[split.axis] = split.position;
        return {lower, upper};
    }

    // Adds the inner node of `split` at the end of `out`, its lower child's subtree right after it
    // and its upper child's after that. `together`: the two are built at once on different
    // threads, the upper one into a subtree of its own that is spliced on after.
    template <typename BuildLower, typename BuildUpper>
    static void addInner(const Split& split, bool together, Subtree& out, BuildLower&& buildLower,
                         BuildUpper&& buildUpper) {
        const std::size_t index = out.nodes.size();
        out.nodes.emplace_back();
        std::uint32_t second;
        if (together) {
            Subtree upperTree;
            tbb::parallel_invoke([&] { buildLower(out); }, [&] { buildUpper(upperTree); });
            second = std::uint32_t(out.nodes.size());
            out.append(upperTree);
        } else {
            buildLower(out);
            second = std::uint32_t(out.nodes.size());
            buildUpper(out);
        }
        Node& node = out.nodes[index];
        node.split = split.position;
        node.axisOrCount = std::uint32_t(split.axis);
        node.other = second;
    }

    Split binnedSplit(const std::vector<std::uint32_t>& items, const FloatBox& voxel) const {
        Split best;
        const double voxelArea = area(voxel);
        if (!(voxelArea > 0)) return best;
        for (int k = 0; k < 3; ++k) {
            const double lowest = voxel.minimum[k], extent = double(voxel.maximum[k]) - lowest;
            if (!(extent > 0)) continue;
            const double binsPerUnit = kBins / extent;
            auto bin = [&](float position) {
                return std::clamp(int((double(position) - lowest) * binsPerUnit), 0, kBins - 1);
            };
            std::array<std::size_t, kBins> starts{}, ends{};
            for (const std::uint32_t item : items) {
                ++starts[std::size_t(bin(std::max(boxes[item].minimum[k], voxel.minimum[k])))];
                ++ends[std::size_t(bin(std::min(boxes[item].maximum[k], voxel.maximum[k])))];
            }
            // At the boundary below bin i: the items starting in a lower bin reach below it, those
            // ending in bin i or above reach above it (an estimate: only the choice rests on it).
            std::size_t below = 0, above = items.size();
            for (int i = 1; i < kBins; ++i) {
                below += starts[std::size_t(i - 1)];
                above -= ends[std::size_t(i - 1)];
                const auto position = float(lowest + extent * i / kBins);
                consider(costs, voxel, voxelArea, k, position, below, 0, above, best);
            }
        }
        return best;
    }

    // The sorted events of `items`' boxes clipped to `voxel`, for the exact sweep.
    Events eventsOf(const std::vector<std::uint32_t>& items, const FloatBox& voxel) const {
        Events events;
        for (auto& list : events) list.reserve(2 * items.size());
        for (const std::uint32_t item : items) addEvents(overlap(boxes[item], voxel), item, events);
        auto sortAxis = [&](int k) { std::sort(events[std::size_t(k)].begin(), events[std::size_t(k)].end()); };
        if (items.size() > kBinnedItems) tbb::parallel_for(0, 3, sortAxis);  // only where binning gave up
        else for (int k = 0; k < 3; ++k) sortAxis(k);
        return events;
    }

    // Builds the node over `events` (its `count` items, clipped to `voxel`) at the end of `out`.
    void build(Events events, std::size_t count, const FloatBox& voxel, int depth, Subtree& out) {
        out.shape.depth = std::max(out.shape.depth, depth);
        const Split split = count <= 1 || depth >= maxDepth ? Split{} : bestSplit(events, count, voxel);
        if (split.axis < 0 || split.cost >= costs.intersection * double(count)) return makeLeaf(events, out);

        const auto [lowerVoxel, upperVoxel] = halves(voxel, split);
        Events lower, upper;
        std::size_t lowerCount = 0, upperCount = 0;
        partition(events, split, lowerVoxel, upperVoxel, lower, lowerCount, upper, upperCount);

        addInner(split, lowerCount + upperCount >= kParallelItems, out,
                 [&](Subtree& into) { build(std::move(lower), lowerCount, lowerVoxel, depth + 1, into); },
                 [&](Subtree& into) { build(std::move(upper), upperCount, upperVoxel, depth + 1, into); });
    }

    // Splits a node's events (freed on the way) into its children's. Items on one side keep their
    // events, still sorted; items on both are clipped to each child, and their new events (few:
    // only the plane cuts them) are sorted and merged in.
    void partition(Events& events, const Split& split, const FloatBox& lowerVoxel, const FloatBox& upperVoxel,
                   Events& lower, std::size_t& lowerCount, Events& upper, std::size_t& upperCount) {
        std::vector<std::uint8_t>& side = sides.local();
        if (side.size() != boxes.size()) side.resize(boxes.size());
        const int axis = split.axis;
        // Which side each item lies on, from its events along the split axis.
        for (const Event& e : events[axis]) side[e.item()] = Both;
        for (const Event& e : events[axis]) {
            switch (e.type()) {
            case EventType::End: if (e.position <= split.position) side[e.item()] = LeftOnly; break;
            case EventType::Start: if (e.position >= split.position) side[e.item()] = RightOnly; break;
            case EventType::Planar:
                if (e.position < split.position || (e.position == split.position && split.planarLeft))
                    side[e.item()] = LeftOnly;
                else
                    side[e.item()] = RightOnly;
                break;
            }
        }
        Events lowerClipped, upperClipped;
        for (const Event& e : events[axis]) {
            if (e.type() == EventType::End) continue;
            switch (side[e.item()]) {
            case LeftOnly: ++lowerCount; break;
            case RightOnly: ++upperCount; break;
            case Both:
                ++lowerCount, ++upperCount;
                addEvents(overlap(boxes[e.item()], lowerVoxel), e.item(), lowerClipped);
                addEvents(overlap(boxes[e.item()], upperVoxel), e.item(), upperClipped);
                break;
            }
        }
        for (int k = 0; k < 3; ++k) {
            // At most two events per item: room for all at once, so that nothing is reallocated.
            lower[k].reserve(2 * lowerCount);
            upper[k].reserve(2 * upperCount);
            for (const Event& e : events[k]) {
                if (side[e.item()] == LeftOnly) lower[k].push_back(e);
                else if (side[e.item()] == RightOnly) upper[k].push_back(e);
            }
            std::vector<Event>().swap(events[k]);
            mergeIn(lower[k], lowerClipped[k]);
            mergeIn(upper[k], upperClipped[k]);
        }
    }

    // Adds `added` (unsorted) to `sorted`, keeping it sorted; `sorted` has room reserved for both.
    static void mergeIn(std::vector<Event>& sorted, std::vector<Event>& added) {
        if (added.empty()) return;
        std::sort(added.begin(), added.end());
        // Merged from the back, in place: no buffer to allocate.
        std::size_t from = sorted.size(), take = added.size();
        sorted.resize(from + take, added[0]);
        std::size_t to = sorted.size();
        while (take > 0) {
            if (from > 0 && added[take - 1] < sorted[from - 1]) sorted[--to] = sorted[--from];
            else sorted[--to] = added[--take];
        }
    }
};

KdTree::KdTree(const std::vector<BoundingBox>& boxes, Costs costs)
    : KdTree(boxes.size(), [&boxes](std::size_t i) { return boxes[i]; }, costs) {}

KdTree::KdTree(std::size_t count, const std::function<BoundingBox(std::size_t)>& boxOf, Costs costs) {
    shape_.items = count;
    if (count == 0) return;
    Builder builder;
    builder.costs = costs;
    builder.boxes.resize(count);
    FloatBox all{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
    for (std::size_t i = 0; i < count; ++i) {
        FloatBox& box = builder.boxes[i];
        const BoundingBox bounds = boxOf(i);
        for (int k = 0; k < 3; ++k) {
            box.minimum[k] = roundedDown(bounds.minimum[k]);
            box.maximum[k] = roundedUp(bounds.maximum[k]);
            all.minimum[k] = std::min(all.minimum[k], box.minimum[k]);
            all.maximum[k] = std::max(all.maximum[k], box.maximum[k]);
        }
    }
    // pbrt's depth limit: deep enough for any sensible scene, and a bound on the walk's stack.
    builder.maxDepth = std::min(kMaxDepth, int(std::lround(8 + 1.3 * std::log2(double(count)))));
    for (int k = 0; k < 3; ++k) {
        bounds_.minimum[k] = all.minimum[k];
        bounds_.maximum[k] = all.maximum[k];
    }
    std::vector<std::uint32_t> everything(count);
    std::iota(everything.begin(), everything.end(), 0u);
    Subtree tree;
    builder.buildBinned(std::move(everything), all, 0, tree);
    nodes_ = std::move(tree.nodes);
    items_ = std::move(tree.items);
    shape_ = tree.shape;
    shape_.items = count;
    shape_.nodes = nodes_.size();
}

KdTree::~KdTree() = default;

namespace {

struct Mailbox {
    std::vector<std::uint32_t> stamps;
    std::uint32_t current = 0;
};

struct WalksOfThisThread {
    // Pointers, since a deeper walk may add one while this one runs; each mailbox on cache lines of its
    // own, since every walk writes its stamp.
    std::vector<std::unique_ptr<OwnCacheLines<Mailbox>>> byDepth;
    std::size_t depth = 0;
};

}  // namespace

KdTree::Walk::Walk(std::size_t items) {
    WalksOfThisThread& walks = perThread<WalksOfThisThread>();
    if (walks.depth == walks.byDepth.size()) walks.byDepth.push_back(std::make_unique<OwnCacheLines<Mailbox>>());
    Mailbox& mailbox = walks.byDepth[walks.depth++]->value;
    // Stamps of other walks are all older than this walk's; new entries, 0, are older still.
    if (mailbox.stamps.size() < items) mailbox.stamps.resize(items, 0);
    if (++mailbox.current == 0) {  // the stamps wrapped round: start afresh
        std::fill(mailbox.stamps.begin(), mailbox.stamps.end(), 0);
        mailbox.current = 1;
    }
    stamps_ = mailbox.stamps.data();
    stamp_ = mailbox.current;
    depth_ = &walks.depth;
}

bool KdTree::clipToBounds(const Ray& ray, double maxDistance, double& tMin, double& tMax) const {
    tMin = 0.0;
    tMax = maxDistance;
    return clipToSlabs(bounds_.minimum, bounds_.maximum, ray, tMin, tMax);
}

}  // namespace povtrace
