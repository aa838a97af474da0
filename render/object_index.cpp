#include "render/object_index.h"

namespace povtrace {

ObjectIndex::ObjectIndex(const std::vector<BoundingBox>& boxes) {
    std::vector<BoundingBox> bounded;
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
        if (isUnbounded(boxes[i])) {
            unbounded_.push_back(i);
        } else {
            bounded_.push_back(i);
            bounded.push_back(boxes[i]);
        }
    }
    if (!bounded.empty()) tree_.emplace(bounded, KdTree::kObjectCosts);
}

}  // namespace povtrace
