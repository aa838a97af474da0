#pragma once
// The directions radiosity samples are gathered along: POV-Ray 3.7's cosine-weighted, low-discrepancy
// set around +Y (a Halton sequence, base 2 for the squared distance from the axis and base 3 for the
// angle about it), a fixed pool of directionPoolSize that the gathering cycles through.

#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace povtrace {

// The `index`-th element (from 0) of the radical-inverse sequence in `base`, in [0, 1).
double radicalInverse(std::size_t index, unsigned base);

class RadiosityDirections {
public:
    explicit RadiosityDirections(std::size_t poolSize);
    std::size_t size() const { return pool_.size(); }
    const glm::dvec3& operator[](std::size_t i) const { return pool_[i % pool_.size()]; }

private:
    std::vector<glm::dvec3> pool_;
};

}  // namespace povtrace
