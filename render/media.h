#pragma once
// Participating media along one stretch of a ray, integrated as POV-Ray 3.7 does it (media.cpp,
// MediaFunction::ComputeMedia): the stretch is cut into the parts the lights reach (spotlight and
// cylinder cones) and the parts they do not, those into sampling intervals, and each interval is
// sampled by the medium's method: 3, adaptive (halving while neighbouring samples differ by more than
// aa_threshold, down to aa_level); 2, evenly spaced; 1, at random places. Every sample adds the
// media's emission and the light they scatter towards the ray, and their extinction dims what lies
// behind.
//
// Several media along the same stretch (all those of the interiors the ray is in, or the scene's)
// are sampled together: the one with the most intervals sets intervals, samples, method, aa_level
// and jitter; the smallest aa_threshold wins; the scattering phase is the mean of the media's.

#include "geometry/ray.h"
#include "scene/light.h"
#include "scene/media.h"
#include "texture/lookup_settings.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <functional>
#include <vector>

namespace povtrace {

// What the media do to light coming along the stretch: it arrives as colour * transmittance + emitted.
struct MediaEffect {
    glm::dvec3 transmittance{1.0};
    glm::dvec3 emitted{0.0};

    glm::dvec3 apply(const glm::dvec3& color) const { return color * transmittance + emitted; }
};

// The light of scene light `index` reaching `point` after the objects (and media) in its way, with
// the direction towards it; false when none reaches it.
using LightReaching = std::function<bool(std::size_t index, const glm::dvec3& point, glm::dvec3& color,
                                         glm::dvec3& towardsLight)>;

struct MediaStretch {
    Ray ray;             // unit direction
    double depth = 0.0;  // how far along it the stretch ends
    // A shadow ray only sees extinction: no emission, no scattering, no lights.
    bool shadowRay = false;
};

// The phase function of one scattering type for light arriving from `towardsLight` and leaving along
// `viewDirection` (both unit; cosine = their dot product), normalised as POV-Ray's are (1 for
// isotropic scattering).
double scatteringPhase(const Scattering& scattering, double cosine);

// `lights` are the scene's, for the parts of the stretch each reaches; `reaching` is asked only for
// those with media_interaction and not shadowless. `random` gives numbers in [0, 1) for method 1 and
// for jitter.
MediaEffect integrateMedia(const std::vector<const Media*>& media, const MediaStretch& stretch,
                           const std::vector<LightSource>& lights, const LightReaching& reaching,
                           const LookupSettings& settings, const std::function<double()>& random);

// The parts [from, to] of a ray (unit direction) within `depth` that a spotlight's cone or a
// cylinder light's beam covers, as POV-Ray's Compute{Spot,Cylinder}LightInterval finds them; false
// when it misses them.
bool spotlightInterval(const LightSource& light, const Ray& ray, double& from, double& to);
bool cylinderLightInterval(const LightSource& light, const Ray& ray, double& from, double& to);

}  // namespace povtrace
