#pragma once
// camera { aperture A blur_samples [MIN,] MAX focal_point P confidence C variance V }: POV-Ray 3.7's
// focal blur. A pixel averages rays that leave from points spread over a lens of diameter A across
// the view and meet where the unblurred ray meets the focal plane (through P, square to the view), so
// that only what lies on that plane is sharp. The rays go in rounds; after each, the pixel stops once
// MIN rays are in and the variance of their mean is below V scaled by chi-square quantiles at
// confidence C. Nothing is random: the lens points are fixed hexagonal grids topped up from a Halton
// sequence, and each ray's position in the pixel comes from POV-Ray's hash and jitter tables,
// indexed by the pixel, so that the picture is POV-Ray's whatever the thread count.

#include "geometry/ray.h"
#include "scene/camera.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <functional>
#include <optional>
#include <vector>

namespace povtrace {

class FocalBlurLens {
public:
    // Whether the camera blurs at all: an aperture and at least one sample.
    static bool enabled(const Camera& camera);

    explicit FocalBlurLens(const Camera& camera);

    // Moves a primary ray to lens point `sample` and aims it at the point where it met the focal
    // plane. Its direction is as the projection makes it, not yet of unit length; (x, y) is its
    // position in the picture as the projection measures it (POV-Ray's pixel centre).
    Ray deflect(const Ray& ray, double x, double y, int sample) const;

    // The traced colour and transmittance of ray `sample` through picture position (x, y), or none
    // where the projection sees nothing there.
    using TraceSample = std::function<std::optional<glm::dvec4>(double x, double y, int sample)>;

    // The pixel at picture position (x, y): its rays averaged (rgb and transmittance).
    glm::dvec4 pixel(double x, double y, const TraceSample& trace) const;

    // Where each ray leaves the lens, in apertures across: within the disc of radius 0.5.
    const std::vector<glm::dvec2>& lensPoints() const { return lensPoints_; }
    // The variance the mean of n rays must stay below for the pixel to stop there.
    double threshold(int n) const { return thresholds_[std::size_t(n - 1)]; }
    // Where ray `sample` of the pixel at (x, y) goes, as an offset within the pixel.
    glm::dvec2 subPixelOffset(double x, double y, int sample) const;

private:
    int maxSamples_ = 0;
    int minSamples_ = 0;
    const int* roundSizes_ = nullptr;  // the hexagonal grids' rounds, 0-terminated; none: rounds of 4
    std::vector<glm::dvec2> lensPoints_;
    std::vector<double> thresholds_;
    double maxJitter_ = 0.0;  // how far a lens point moves, at most, in each direction
    double radius_ = 0.0;     // half the aperture
    glm::dvec3 location_{0.0};
    glm::dvec3 across_{0.0}, down_{0.0};  // the lens's axes, square to the view
    double focalScale_ = 1.0;             // the focal distance over the direction's length
};

}  // namespace povtrace
