#pragma once
// Turns a scene into a picture: one primary ray per pixel (more with anti-aliasing), traced and shaded.

#include "geometry/kd_tree.h"
#include "geometry/statistics.h"
#include "image/image.h"
#include "scene/scene.h"

#include <functional>

namespace povtrace {

struct AntialiasSettings {
    bool enabled = false;
    double threshold = 0.3;
    int method = 1;
    int depth = 3;
    double jitterAmount = 1.0;  // 0: no jitter (POV-Ray's -J)
    double gamma = 2.5;         // Antialias_Gamma: colours are compared after this gamma
};

// The part of the picture to render, in pixels, end exclusive. Pixels outside it stay black (and
// transparent with +UA).
struct PixelRegion {
    int startColumn = 0, endColumn = 0, startRow = 0, endRow = 0;
};

struct RenderSettings {
    int width = 160;
    int height = 120;
    PixelRegion region;  // all zero: the whole picture
    AntialiasSettings antialias;
    int threads = 0;  // 0: every core
    bool outputAlpha = false;
    // Called as blocks of the picture are finished (from any thread, one call at a time).
    std::function<void(std::size_t blocksDone, std::size_t blocks)> progress;
};

// What a render did, for the statistics: POV-Ray's "bounding time" (building the kd-tree) and
// trace time, the tree's shape, and the counters of geometry/statistics.h.
struct RenderReport {
    double buildSeconds = 0, traceSeconds = 0;
    int threads = 0;
    std::size_t pixels = 0;
    std::size_t objects = 0, unboundedObjects = 0;
    KdTree::Shape tree;
    Statistics statistics;
};

// Starts the thread library (oneTBB). Its first use loads another shared library, and the dynamic
// linker stays locked for as long as any other thread is loading one: the image module's ~260 take a
// third of a second on an idle machine and several on a busy one. Call it before such a load begins,
// so that parsing (meshes build their kd-trees with threads) and tracing never wait for it.
void startThreadLibrary();

// A picture in linear light (or in the scene's own values where gamma handling is off).
Image render(const Scene& scene, const RenderSettings& settings, RenderReport* report = nullptr);

}  // namespace povtrace
