#pragma once
// global_settings { radiosity { ... } }: the indirect diffuse light POV-Ray 3.7 gathers in place of
// the constant ambient term. The defaults are POV-Ray 3.7's.

namespace povtrace {

struct RadiositySettings {
    double brightness = 1.0;
    int count = 35;                 // rays per sample at the first bounce
    int directionPoolSize = 1600;   // count's second value: the directions those rays are drawn from
    double errorBound = 1.8;
    double grayThreshold = 0.0;
    double lowErrorFactor = 0.5;    // the pretrace works to error_bound times this
    double minimumReuse = 0.015;
    bool minimumReuseSet = false;
    double maximumReuse = 0.2;
    bool maximumReuseSet = false;
    int nearestCount = 5;
    int adaptiveCoverage = 0;       // nearest_count's second value (adaptive pretrace)
    int recursionLimit = 2;
    double maxSample = -1.0;        // below 0: no limit on a sample ray's brightness
    double adcBailout = 0.01;
    bool normal = false;            // gather around the perturbed normal
    bool media = false;
    bool subsurface = false;
    double pretraceStart = 0.08;
    double pretraceEnd = 0.04;
    bool alwaysSample = false;
    double defaultImportance = 1.0;
};

}  // namespace povtrace
