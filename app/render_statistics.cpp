#include "app/render_statistics.h"

#include <cstdio>
#include <ostream>
#include <string>

namespace povtrace {

namespace {

const char* const kRule = "----------------------------------------------------------------------------\n";

std::string line(const char* format, auto... values) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, format, values...);
    return buffer;
}

std::string testRow(std::string_view name, std::uint64_t tests, std::uint64_t hits) {
    const double percent = tests ? 100.0 * double(hits) / double(tests) : 0.0;
    return line("%-28.*s %15llu %15llu %9.2f\n", int(name.size()), name.data(), (unsigned long long)tests,
                (unsigned long long)hits, percent);
}

}  // namespace

void printStatistics(std::ostream& out, const RenderedPicture& picture, int width, int height) {
    const RenderReport& r = picture.report;
    const Statistics& s = r.statistics;
    auto rays = [&](RayKind kind) { return (unsigned long long)s.rays[std::size_t(kind)]; };
    unsigned long long allRays = 0;
    for (std::uint64_t n : s.rays) allRays += n;

    out << kRule << "Render Statistics\n" << line("Image Resolution %d x %d\n", width, height) << kRule;
    out << line("Pixels:  %15zu   Samples: %15llu   Smpls/Pxl: %.2f\n", r.pixels, rays(RayKind::Camera),
                r.pixels ? double(rays(RayKind::Camera)) / double(r.pixels) : 0.0);
    out << line("Rays:    %15llu\n", allRays) << kRule;
    out << "Ray->Shape Intersection          Tests       Succeeded  Percentage\n" << kRule;
    for (std::size_t i = 0; i < Statistics::kShapes; ++i)
        if (s.shapeTests[i]) out << testRow(shapeName(i), s.shapeTests[i], s.shapeHits[i]);
    for (Extra what : {Extra::MeshTriangle, Extra::BoundingBox})
        if (const auto tests = s.extraTests[std::size_t(what)]) out << testRow(extraName(what), tests, s.extraHits[std::size_t(what)]);
    out << kRule;
    const std::size_t cache = std::size_t(Extra::ShadowCacheHit);
    out << line("Shadow Ray Tests:  %15llu   Shadow Cache Hits: %15llu of %llu\n", rays(RayKind::Shadow),
                (unsigned long long)s.extraHits[cache], (unsigned long long)s.extraTests[cache]);
    out << line("Reflected Rays:    %15llu\n", rays(RayKind::Reflected));
    out << line("Refracted Rays:    %15llu\n", rays(RayKind::Refracted));
    out << line("Transmitted Rays:  %15llu\n", rays(RayKind::Transmitted)) << kRule;
    const KdTree::Shape& t = r.tree;
    out << line("kd-tree: %zu objects (%zu unbounded, tested by every ray), %zu nodes, %zu leaves (%zu empty),\n",
                r.objects, r.unboundedObjects, t.nodes, t.leaves, t.emptyLeaves)
        << line("         depth %d, %.2f leaf references per object\n", t.depth,
                t.items ? double(t.references) / double(t.items) : 0.0);
    out << line("Parse Time:     %10.3f s\n", picture.parseSeconds);
    out << line("Bounding Time:  %10.3f s (kd-tree build and scene set-up)\n", r.buildSeconds);
    out << line("Trace Time:     %10.3f s using %d thread(s)\n", r.traceSeconds, r.threads) << kRule;
}

}  // namespace povtrace
