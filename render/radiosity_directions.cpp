#include "render/radiosity_directions.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace povtrace {

double radicalInverse(std::size_t index, unsigned base) {
    // POV-Ray's sequence starts at 1: element 0 is the inverse of 1.
    std::size_t i = index + 1;
    double value = 0.0, digitWeight = 1.0 / base;
    while (i > 0) {
        value += double(i % base) * digitWeight;
        i /= base;
        digitWeight /= base;
    }
    return value;
}

RadiosityDirections::RadiosityDirections(std::size_t poolSize) {
    pool_.reserve(std::max<std::size_t>(poolSize, 1));
    for (std::size_t i = 0; i < std::max<std::size_t>(poolSize, 1); ++i) {
        // Uniform on the unit disc, lifted onto the hemisphere: the density goes as cos(theta).
        const double r = std::sqrt(radicalInverse(i, 2));
        const double angle = 2.0 * std::numbers::pi * radicalInverse(i, 3);
        const double x = r * std::cos(angle), z = r * std::sin(angle);
        pool_.push_back({x, std::sqrt(std::max(0.0, 1.0 - x * x - z * z)), z});
    }
}

}  // namespace povtrace
