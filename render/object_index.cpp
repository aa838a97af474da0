#include "render/object_index.h"

#include <algorithm>
#include <numeric>

namespace povtrace {

namespace {

constexpr std::uint32_t kLeafSize = 4;

bool isUnbounded(const BoundingBox& box) {
    for (int axis = 0; axis < 3; ++axis)
        if (box.maximum[axis] >= kUnboundedExtent || box.minimum[axis] <= -kUnboundedExtent) return true;
    return false;
}

BoundingBox around(const BoundingBox& a, const BoundingBox& b) {
    return {glm::min(a.minimum, b.minimum), glm::max(a.maximum, b.maximum)};
}

}  // namespace

ObjectIndex::ObjectIndex(const std::vector<BoundingBox>& boxes) {
    for (std::uint32_t i = 0; i < boxes.size(); ++i) (isUnbounded(boxes[i]) ? unbounded_ : items_).push_back(i);
    if (!items_.empty()) {
        nodes_.reserve(2 * items_.size());
        build(0, std::uint32_t(items_.size()), boxes);
    }
}

std::uint32_t ObjectIndex::build(std::uint32_t begin, std::uint32_t end, const std::vector<BoundingBox>& boxes) {
    const std::uint32_t index = std::uint32_t(nodes_.size());
    nodes_.emplace_back();
    BoundingBox box = boxes[items_[begin]];
    for (std::uint32_t i = begin + 1; i < end; ++i) box = around(box, boxes[items_[i]]);
    nodes_[index].box = box;
    if (end - begin <= kLeafSize) {
        nodes_[index].first = begin;
        nodes_[index].count = end - begin;
        return index;
    }
    const glm::dvec3 extent = box.maximum - box.minimum;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const std::uint32_t middle = begin + (end - begin) / 2;
    auto centre = [&](std::uint32_t item) { return boxes[item].minimum[axis] + boxes[item].maximum[axis]; };
    std::nth_element(items_.begin() + begin, items_.begin() + middle, items_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) { return centre(a) < centre(b) || (centre(a) == centre(b) && a < b); });
    build(begin, middle, boxes);
    nodes_[index].first = build(middle, end, boxes);
    return index;
}

bool ObjectIndex::enters(const BoundingBox& box, const Ray& ray, const glm::dvec3& inverse, double maxDistance) {
    double tNear = 0.0, tFar = maxDistance;
    for (int axis = 0; axis < 3; ++axis) {
        if (ray.direction[axis] == 0.0) {
            if (ray.origin[axis] < box.minimum[axis] || ray.origin[axis] > box.maximum[axis]) return false;
            continue;
        }
        double t1 = (box.minimum[axis] - ray.origin[axis]) * inverse[axis];
        double t2 = (box.maximum[axis] - ray.origin[axis]) * inverse[axis];
        if (t1 > t2) std::swap(t1, t2);
        tNear = std::max(tNear, t1);
        tFar = std::min(tFar, t2);
        if (tNear > tFar) return false;
    }
    return true;
}

}  // namespace povtrace
