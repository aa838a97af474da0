#include "render/gamma.h"

#include <cstdlib>
#include <strings.h>

namespace povtrace {

GammaPolicy gammaPolicy(const Scene& scene) {
    if (scene.globals.assumedGamma) return {true, *scene.globals.assumedGamma, scene.languageVersion < 3.7};
    // Without assumed_gamma, 3.7 scenes default to 1.0; older ones switch gamma handling off.
    if (scene.languageVersion >= 3.7) return {true, 1.0};
    return {false, 1.0};
}

Encoding fileEncoding(const GammaPolicy& policy, const std::optional<std::string>& fileGamma) {
    if (!policy.enabled) return {Encoding::Curve::None, 1.0};
    if (!fileGamma || strcasecmp(fileGamma->c_str(), "srgb") == 0) return {Encoding::Curve::Srgb, 2.2};
    const double gamma = std::atof(fileGamma->c_str());
    if (gamma <= 0) return {Encoding::Curve::Srgb, 2.2};
    return {Encoding::Curve::Power, gamma};
}

}  // namespace povtrace
