#pragma once
// Which of the scene's objects a ray may hit, found without testing every one: a bounding volume
// hierarchy over the bounded objects' boxes (split at the median of the longest axis), with the
// unbounded ones (planes, infinite CSG) kept in a list tested for every ray. A stand-in until the
// SAH kd-tree of the acceleration issue replaces it behind the same interface.

#include "geometry/bounds.h"
#include "geometry/ray.h"

#include <cstdint>
#include <vector>

namespace povtrace {

class ObjectIndex {
public:
    // `boxes[i]` bounds item i; a box reaching kUnboundedExtent counts as unbounded.
    explicit ObjectIndex(const std::vector<BoundingBox>& boxes);

    // Calls visit(item, maxDistance) for every item whose box the ray enters before maxDistance,
    // nearer boxes first where that is cheap to tell. `visit` may shorten maxDistance (a nearer hit
    // was found) and returns false to stop the walk.
    template <typename Visit>
    void forEachCandidate(const Ray& ray, double& maxDistance, Visit&& visit) const;

private:
    struct Node {
        BoundingBox box;
        std::uint32_t first = 0;  // a leaf: its items start here in items_; an inner node: its second child
        std::uint32_t count = 0;  // items in a leaf, 0 for an inner node (first child follows it)
    };
    template <typename Visit>
    bool visitTree(const Ray& ray, double& maxDistance, Visit& visit) const;  // false: visit stopped it
    std::uint32_t build(std::uint32_t begin, std::uint32_t end, const std::vector<BoundingBox>& boxes);
    static bool enters(const BoundingBox& box, const Ray& ray, const glm::dvec3& inverse, double maxDistance);

    std::vector<Node> nodes_;
    std::vector<std::uint32_t> items_;      // bounded items, in leaf order
    std::vector<std::uint32_t> unbounded_;  // tested for every ray
};

template <typename Visit>
void ObjectIndex::forEachCandidate(const Ray& ray, double& maxDistance, Visit&& visit) const {
    // Unbounded objects first: on a tie (a box standing on a plane) the plane wins, which matches
    // POV-Ray's pictures more often than the other order (measured on scenes/refraction_glass.pov).
    for (std::uint32_t item : unbounded_)
        if (!visit(item, maxDistance)) return;
    visitTree(ray, maxDistance, visit);
}

template <typename Visit>
bool ObjectIndex::visitTree(const Ray& ray, double& maxDistance, Visit& visit) const {
    if (nodes_.empty()) return true;
    const glm::dvec3 inverse = 1.0 / ray.direction;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (!enters(node.box, ray, inverse, maxDistance)) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                if (!visit(items_[i], maxDistance)) return false;
            continue;
        }
        const std::uint32_t here = std::uint32_t(&node - nodes_.data());
        if (top + 2 > 64) continue;  // cannot happen with a balanced tree of < 2^60 items
        stack[top++] = node.first;  // second child
        stack[top++] = here + 1;    // first child, visited first
    }
    return true;
}

}  // namespace povtrace
