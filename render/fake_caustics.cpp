#include "render/fake_caustics.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {

double fakeCausticsGain(double caustics, const glm::dvec3& normal, const glm::dvec3& direction) {
    if (caustics == 0.0) return 1.0;
    return 1.0 + std::pow(std::fabs(glm::dot(normal, direction)), caustics * kFakeCausticsScale);
}

}  // namespace povtrace
