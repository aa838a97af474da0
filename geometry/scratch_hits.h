#pragma once
// Scratch lists for the hits of one call, reused across calls on this thread so that finding a hit
// allocates nothing once the lists have grown. Calls nest (CSG inside CSG, a shape's nearest hit
// inside a CSG's): each level borrows a list of its own.

#include "geometry/per_thread.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace povtrace {

template <typename Hit>
class ScratchHits {
public:
    ScratchHits() : pool_(perThread<Pool>()), list_(pool_.take()) { list_.clear(); }
    ~ScratchHits() { --pool_.depth; }
    ScratchHits(const ScratchHits&) = delete;
    ScratchHits& operator=(const ScratchHits&) = delete;
    std::vector<Hit>& operator*() { return list_; }
    std::vector<Hit>* operator->() { return &list_; }

private:
    struct Pool {
        // Each list on the heap: a deeper level adding its list leaves the shallower levels' where they are.
        // Each list on cache lines of its own too: its size changes with every hit.
        std::vector<std::unique_ptr<OwnCacheLines<std::vector<Hit>>>> lists;
        std::size_t depth = 0;
        std::vector<Hit>& take() {
            if (depth == lists.size()) lists.push_back(std::make_unique<OwnCacheLines<std::vector<Hit>>>());
            return lists[depth++]->value;
        }
    };
    Pool& pool_;
    std::vector<Hit>& list_;
};

}  // namespace povtrace
