#include "geometry/statistics.h"

#include "geometry/per_thread.h"
#include <mutex>
#include <vector>

namespace povtrace {

namespace {

// Every thread's counters.
struct Registry {
    std::mutex mutex;
    std::vector<Statistics*> live;
};

Registry& registry() {
    static Registry* r = new Registry;  // outlives every thread's counters
    return *r;
}

// Never destroyed (geometry/per_thread.h), so a thread's counts stay in the sum after it ends.
struct ThreadCounters {
    Statistics statistics;
    ThreadCounters() {
        std::lock_guard lock(registry().mutex);
        registry().live.push_back(&statistics);
    }
};

template <typename Array>
void add(Array& to, const Array& from) {
    for (std::size_t i = 0; i < to.size(); ++i) to[i] += from[i];
}

}  // namespace

Statistics& Statistics::operator+=(const Statistics& other) {
    add(shapeTests, other.shapeTests);
    add(shapeHits, other.shapeHits);
    add(extraTests, other.extraTests);
    add(extraHits, other.extraHits);
    add(rays, other.rays);
    return *this;
}

Statistics& registerThreadStatistics() { return perThread<ThreadCounters>().statistics; }

Statistics collectStatistics() {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    Statistics sum;
    for (const Statistics* s : r.live) sum += *s;
    return sum;
}

void resetStatistics() {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    for (Statistics* s : r.live) *s = {};
}

std::string_view shapeName(std::size_t index) {
    // In the order of the Shape variant (scene/shape.h).
    static constexpr std::string_view names[] = {
        "Sphere", "Plane", "CSG", "Box", "Cylinder", "Cone", "Disc", "Torus", "Triangle", "Smooth Triangle",
        "Polygon", "Prism", "Lathe", "Surface of Revolution", "Superellipsoid", "Blob", "Quadric", "Polynomial",
        "Bicubic Patch", "Ovus", "Height Field", "Text", "Mesh", "Sphere Sweep", "Isosurface", "Parametric",
        "Julia Fractal"};
    static_assert(std::size(names) == Statistics::kShapes, "one name per shape");
    return names[index];
}

std::string_view extraName(Extra what) {
    static constexpr std::string_view names[] = {"Bounding Box", "Mesh Triangle", "Shadow Cache"};
    static_assert(std::size(names) == std::size_t(Extra::Count), "one name per counter");
    return names[std::size_t(what)];
}

}  // namespace povtrace
