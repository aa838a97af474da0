#pragma once
// The radiosity samples gathered so far and the test that decides which of them a new point may
// reuse (Ward's irradiance caching as POV-Ray 3.7 does it): a sample counts where the point lies
// within its harmonic-mean distance times the error bound (less towards the nearest surface it saw)
// and the normals agree, weighted by how far inside that bound the point lies.
//
// The samples are filed by bounce depth and by the size of the sphere they can reach, each in a cell
// of a grid at least twice that size (a linear octree): a point finds every sample that may reach it
// in the 2x2x2 cells nearest it at each size. The order samples are visited in is fixed, so a lookup
// does not depend on timing.

#include <glm/vec3.hpp>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace povtrace {

struct RadiositySample {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0};
    glm::dvec3 toNearest{0.0};  // the direction of the nearest surface the gathering rays met
    glm::dvec3 illuminance{0.0};
    double harmonicMeanDistance = 0.0;
    double nearestDistance = 0.0;
    double quality = 1.0;
    int bounce = 0;             // the radiosity recursion depth it was gathered at
    bool final = false;         // gathered during the final render, not the pretrace
};

// What a lookup found: the weights' sum and the weighted mean of the samples' illuminance.
struct RadiosityReuse {
    double weight = 0.0;
    glm::dvec3 illuminance{0.0};
};

// The weight of one sample for a point, 0 where it is not to be reused. `errorBound` is the bound
// in force; `smooth`: the final render's first bounce, whose weights fall off along a pseudo-sigmoid
// rather than linearly.
double reuseWeight(const RadiositySample& sample, const glm::dvec3& point, const glm::dvec3& normal,
                   double errorBound, bool smooth);

class RadiosityCache {
public:
    // `reach`: the radius beyond which the sample is surely of no use to any lookup.
    void add(const RadiositySample& sample, double reach);
    // The samples of bounce depth `bounce` that `point` may reuse.
    RadiosityReuse find(const glm::dvec3& point, const glm::dvec3& normal, double errorBound, int bounce,
                        bool smooth) const;
    // Adds what this cache holds for `point` to `reuse` (unnormalised: weight sums and weighted sums).
    void accumulate(const glm::dvec3& point, const glm::dvec3& normal, double errorBound, int bounce, bool smooth,
                    RadiosityReuse& sums) const;
    // Files every sample of `other` here, in the order they were added there.
    void append(const RadiosityCache& other);
    std::size_t size() const { return samples_.size(); }
    void clear();

private:
    struct CellKey {
        int bounce, level;
        std::int64_t x, y, z;
        bool operator==(const CellKey&) const = default;
    };
    struct CellHash {
        std::size_t operator()(const CellKey& k) const;
    };
    std::vector<RadiositySample> samples_;
    std::vector<double> reaches_;
    std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> cells_;
    std::vector<std::vector<int>> levels_;  // per bounce depth, the grid sizes in use, ascending
};

}  // namespace povtrace
