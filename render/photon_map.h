#pragma once
// The surface photon map: where photons from the lights landed after a target object bent or
// mirrored them, in a kd-tree, and the density estimate that turns the nearest of them into light
// (POV-Ray 3.7's photon mapping).

#include "scene/photons.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

struct Photon {
    glm::dvec3 position{0.0};
    glm::dvec3 toLight{0.0, 1.0, 0.0};  // unit, back along the way the photon came
    glm::dvec3 color{0.0};              // its share of the light, scaled to the spacing it was shot at
    int axis = 0;                       // the kd-tree's split at this photon
};

// The photons found around a point, and the radius of the disc they were found in.
struct GatheredPhotons {
    std::vector<const Photon*> photons;
    double radius = 0.0;
};

class PhotonMap {
public:
    void add(const Photon& photon) { photons_.push_back(photon); }
    bool empty() const { return photons_.empty(); }
    std::size_t size() const { return photons_.size(); }
    const std::vector<Photon>& photons() const { return photons_; }

    // Balances the kd-tree, then picks the first gather radius from the settings, or, when they give
    // none, from the photons' own density: the radius that holds `gatherMax` photons where they lie
    // as densely as on average, widened where many lie thinner than that.
    void build(const PhotonSettings& settings);
    double gatherRadius() const { return gatherRadius_; }

    // The up to `maxCount` photons nearest `point` within `maxRadius`. With `normal`, distances off
    // the surface count 16 times their share more, so that photons round a corner stay out.
    GatheredPhotons gather(const glm::dvec3& point, double maxRadius, int maxCount,
                           const glm::dvec3* normal = nullptr) const;
    // POV-Ray's adaptive gather: from the first radius, widened by twice that while fewer than
    // `gatherMin` photons were found and the density holds (within expandTolerance) or too few are
    // found to judge (fewer than expandMin).
    GatheredPhotons gatherAdaptive(const glm::dvec3& point, const glm::dvec3& normal, const PhotonSettings& settings) const;

private:
    void balance(std::size_t begin, std::size_t end);
    void search(std::size_t begin, std::size_t end, const glm::dvec3& point, const glm::dvec3* normal,
                std::size_t maxCount, std::vector<std::pair<double, const Photon*>>& heap, double& limit) const;

    std::vector<Photon> photons_;
    double gatherRadius_ = 0.0;
    int gatherSteps_ = 2;
};

// The light the gathered photons bring, before the surface's own terms: each photon's colour over
// the disc's area, pi r^2.
glm::dvec3 photonDensity(const GatheredPhotons& gathered);

}  // namespace povtrace
