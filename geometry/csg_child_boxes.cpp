#include "geometry/csg_child_boxes.h"

#include "geometry/bounds.h"
#include "geometry/intersect.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// What bounds() is known to hold of an object: every point of its surface that a ray may hit, and
// every point of its inside (which intersection and difference boxes rely on: their surfaces are
// kept only inside other children).
struct Holds {
    bool hits = false;
    bool inside = false;
};

Holds holdsOf(const SceneObject& object);

// The primitives whose hits are solved in closed form and whose bounds() box is tight around the
// shape (the others are left to their own tests). A disc's inside is a half-space, held by no box;
// a triangle's or polygon's is empty.
struct PrimitiveHolds {
    Holds operator()(const Sphere&) const { return {true, true}; }
    Holds operator()(const Box&) const { return {true, true}; }
    Holds operator()(const Cylinder&) const { return {true, true}; }
    Holds operator()(const Cone&) const { return {true, true}; }
    Holds operator()(const Triangle&) const { return {true, true}; }
    Holds operator()(const SmoothTriangle&) const { return {true, true}; }
    Holds operator()(const Polygon&) const { return {true, true}; }
    Holds operator()(const Disc&) const { return {true, false}; }
    template <typename Other>
    Holds operator()(const Other&) const { return {}; }
};

// bounds() narrows an intersection's box to each child's that is neither inverse nor a plane (a
// plane cuts it, or bounds nothing): such a child must hold its inside, and its hits too.
bool narrowsSoundly(const SceneObject& child) {
    if (child.inverse || std::holds_alternative<Plane>(child.shape)) return true;
    const Holds holds = holdsOf(child);
    return holds.hits && holds.inside;
}

Holds csgHolds(const Csg& csg) {
    if (csg.children.empty()) return {};
    switch (csg.kind) {
    case CsgKind::Union:
    case CsgKind::Merge: {
        Holds all{true, true};
        for (const SceneObject& child : csg.children) {
            const Holds holds = holdsOf(child);
            all.hits = all.hits && holds.hits;
            all.inside = all.inside && holds.inside;
        }
        return all;
    }
    case CsgKind::Intersection: {
        const bool sound = std::all_of(csg.children.begin(), csg.children.end(), narrowsSoundly);
        return {sound, sound};
    }
    case CsgKind::Difference: {
        // The box is the first child's; the others' surfaces are kept only inside it.
        const Holds first = holdsOf(csg.children.front());
        const bool sound = first.hits && first.inside;
        return {sound, sound};
    }
    }
    return {};
}

// Clipping and bounding only take hits and inside away. An inverse object's inside is unbounded.
Holds holdsOf(const SceneObject& object) {
    const auto* csg = std::get_if<Csg>(&object.shape);
    Holds holds = csg ? csgHolds(*csg) : std::visit(PrimitiveHolds{}, object.shape);
    if (object.inverse) holds.inside = false;
    return holds;
}

// bounds() keeps single precision (a relative error near 1e-7 at each corner); the shapes' hits are
// off their exact surfaces by double rounding. A margin far above both, and still far below any
// distance that matters to which child a ray meets.
constexpr double kRelativeMargin = 1e-6;

}  // namespace

CsgChildBox csgChildBox(const SceneObject& child) {
    CsgChildBox box;
    box.closedSolid = insideChangesOnlyAtHits(child);
    const Holds holds = holdsOf(child);
    if (child.inverse || !holds.hits) return box;
    const BoundingBox b = bounds(child);
    if (isUnbounded(b)) return box;
    double reach = 1.0;
    for (int axis = 0; axis < 3; ++axis) reach = std::max({reach, std::abs(b.minimum[axis]), std::abs(b.maximum[axis])});
    const double margin = kRelativeMargin * reach;
    box.minimum = b.minimum - margin;
    box.maximum = b.maximum + margin;
    box.bounded = true;
    return box;
}

void boxCsgChildren(SceneObject& object) {
    for (SceneObject& clip : object.clippedBy) boxCsgChildren(clip);
    for (SceneObject& bound : object.boundedBy) boxCsgChildren(bound);
    auto* csg = std::get_if<Csg>(&object.shape);
    if (!csg) return;
    csg->childBoxes.clear();
    csg->childBoxes.reserve(csg->children.size());
    for (SceneObject& child : csg->children) {
        boxCsgChildren(child);
        csg->childBoxes.push_back(csgChildBox(child));
    }
}

}  // namespace povtrace
