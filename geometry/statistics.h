#pragma once
// Counters behind POV-Ray-style render statistics: rays by kind and ray-shape tests by shape. Each
// thread counts into its own copy, so counting costs no synchronisation; the copies are summed when
// the statistics are printed. Counting never changes what is rendered.

#include "scene/shape.h"

#include <array>
#include <cstdint>
#include <string_view>
#include <variant>

namespace povtrace {

enum class RayKind { Camera, Shadow, Reflected, Refracted, Transmitted, Count };

// What a ray was tested against besides the shapes themselves.
enum class Extra { BoundingBox, MeshTriangle, ShadowCacheHit, Count };

struct Statistics {
    static constexpr std::size_t kShapes = std::variant_size_v<Shape>;
    std::array<std::uint64_t, kShapes> shapeTests{}, shapeHits{};  // by Shape's variant index
    std::array<std::uint64_t, std::size_t(Extra::Count)> extraTests{}, extraHits{};
    std::array<std::uint64_t, std::size_t(RayKind::Count)> rays{};

    void countRay(RayKind kind) { ++rays[std::size_t(kind)]; }
    void countTest(const Shape& shape, bool hit) {
        ++shapeTests[shape.index()];
        shapeHits[shape.index()] += hit;
    }
    void countTest(Extra what, bool hit) {
        ++extraTests[std::size_t(what)];
        extraHits[std::size_t(what)] += hit;
    }
    Statistics& operator+=(const Statistics& other);
};

Statistics& registerThreadStatistics();
// This thread's counters. Inline, since every ray and every test counts: a pointer per thread, never
// destroyed (see geometry/per_thread.h), set on the thread's first count.
inline thread_local Statistics* threadCounters = nullptr;
inline Statistics& threadStatistics() {
    if (!threadCounters) threadCounters = &registerThreadStatistics();
    return *threadCounters;
}
// The sum of every thread's counters since the last reset. Call when no rays are being traced.
Statistics collectStatistics();
void resetStatistics();

// POV-Ray's name for the shape with this variant index ("Sphere", "Mesh", ...).
std::string_view shapeName(std::size_t index);
std::string_view extraName(Extra what);

}  // namespace povtrace
