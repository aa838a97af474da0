#pragma once
// global_settings { photons { } }: how photons are shot at the target objects and gathered back
// when the picture is traced (POV-Ray 3.7's defaults).

#include <optional>
#include <string>

namespace povtrace {

struct PhotonSettings {
    double spacing = 0.0;  // surface_separation: the distance between photons where they land
    int count = 0;         // count N instead of spacing: about N photons
    int gatherMin = 20;
    int gatherMax = 100;
    int mediaSteps = 0;  // media photons: off
    double mediaFactor = 1.0;
    double jitter = 0.4;
    std::optional<int> maxTraceLevel;  // unset: the scene's
    std::optional<double> adcBailout;  // unset: the scene's
    double autostop = 0.5;  // a fraction of the target's bounding cone
    double expandTolerance = 0.2;
    int expandMin = 40;
    double gatherRadius = 0.0;  // 0: worked out from the photons' density
    double gatherRadiusMultiplier = 1.0;
    double mediaGatherRadius = 0.0;
    double mediaGatherRadiusMultiplier = 1.0;
    std::string saveFile;
    std::string loadFile;
};

}  // namespace povtrace
