#pragma once
// Which of the scene's objects a ray may hit, found without testing every one: the bounded objects
// in a kd-tree (geometry/kd_tree.h), the unbounded ones (planes, infinite CSG) in a short list
// tested for every ray.

#include "geometry/bounds.h"
#include "geometry/kd_tree.h"
#include "geometry/ray.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace povtrace {

class ObjectIndex {
public:
    // `boxes[i]` bounds item i; a box reaching kUnboundedExtent counts as unbounded.
    explicit ObjectIndex(const std::vector<BoundingBox>& boxes);

    // Calls visit(item, maxDistance) for each unbounded item, then for every bounded item whose cell
    // the ray crosses before maxDistance, nearer cells first, each item at most once. `visit` may
    // shorten maxDistance (a nearer hit was found) and returns false to stop the walk.
    template <typename Visit>
    void forEachCandidate(const Ray& ray, double& maxDistance, Visit&& visit) const;

    std::size_t unboundedCount() const { return unbounded_.size(); }
    const KdTree* tree() const { return tree_ ? &*tree_ : nullptr; }

private:
    std::vector<std::uint32_t> bounded_;    // the tree's item i is bounded_[i]
    std::vector<std::uint32_t> unbounded_;  // tested for every ray
    std::optional<KdTree> tree_;
};

template <typename Visit>
void ObjectIndex::forEachCandidate(const Ray& ray, double& maxDistance, Visit&& visit) const {
    // Unbounded objects first: on a tie (a box standing on a plane) the plane wins, which matches
    // POV-Ray's pictures more often than the other order (measured on scenes/refraction_glass.pov).
    for (std::uint32_t item : unbounded_)
        if (!visit(item, maxDistance)) return;
    if (tree_)
        tree_->forEachCandidate(ray, maxDistance, [&](std::uint32_t i, double& distance) { return visit(bounded_[i], distance); });
}

}  // namespace povtrace
