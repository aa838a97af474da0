#include "geometry/height_field_hits.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray works in grid units: x and z count cells, y counts 16-bit height steps with 65536 to the
// unit (so white, 65535, sits a step below 1). Every test below runs in those units, so that its
// tolerances mean what POV-Ray's mean.
constexpr double kStepsPerUnit = 65536.0;
// Ray-plane tests closer to parallel than this give no hit.
constexpr double kParallel = 1e-10;
// How far outside a triangle, in cell units, a crossing still counts.
constexpr double kEdgeTolerance = 1e-4;
// The box around the heights is widened by this many steps.
constexpr double kBoxMargin = 1e-3;
// Crossings nearer the ray's origin than this are not looked for.
constexpr double kNearest = 1e-6;

struct Grid {
    const HeightGrid& heights;
    int columns, rows;  // points, not cells
    double water;       // the lowest height that exists, in steps

    double at(int column, int row) const { return heights.at(column, row); }
    glm::dvec3 scale() const { return {columns - 1.0, kStepsPerUnit, rows - 1.0}; }
};

bool gridOf(const HeightField& field, const HeightGrid*& heights) {
    heights = field.grid.get();
    return heights && heights->columns >= 2 && heights->rows >= 2;
}

Grid makeGrid(const HeightGrid& heights, const HeightField& field) {
    return {heights, heights.columns, heights.rows, field.waterLevel * kStepsPerUnit - kBoxMargin};
}

// The triangle of cell (x, z) nearer its (x, z) corner, or the other one.
struct Facet {
    glm::dvec3 corner;  // a point of its plane
    glm::dvec3 normal;  // upward, in grid units
};

Facet lowerFacet(const Grid& g, int x, int z) {
    const double y1 = g.at(x, z), y2 = g.at(x + 1, z), y3 = g.at(x, z + 1);
    return {{double(x), y1, double(z)}, {y1 - y2, 1.0, y1 - y3}};
}

Facet upperFacet(const Grid& g, int x, int z) {
    const double y4 = g.at(x + 1, z + 1), y2 = g.at(x + 1, z), y3 = g.at(x, z + 1);
    return {{x + 1.0, y4, z + 1.0}, {y3 - y4, 1.0, y2 - y4}};
}

// The normal POV-Ray stores at grid point (j, i) of a smooth field: the mean of the unit normals of
// the (up to) four triangles fanned around it towards its neighbours, as 16-bit fixed point.
glm::dvec3 vertexNormal(const Grid& g, int j, int i) {
    const int fan[4][4] = {{1, 0, 0, 1}, {0, 1, -1, 0}, {-1, 0, 0, -1}, {0, -1, 1, 0}};
    glm::dvec3 sum(0.0);
    const glm::dvec3 center(j, g.at(j, i), i);
    for (const auto& f : fan) {
        const int x1 = j + f[0], z1 = i + f[1], x2 = j + f[2], z2 = i + f[3];
        if (std::min({x1, z1, x2, z2}) < 0 || std::max(x1, x2) >= g.columns || std::max(z1, z2) >= g.rows) continue;
        const glm::dvec3 a(x1, g.at(x1, z1), z1), b(x2, g.at(x2, z2), z2);
        glm::dvec3 n = glm::normalize(glm::cross(b - center, a - center));
        if (n.y < 0) n = -n;
        sum += n;
    }
    const glm::dvec3 unit = glm::normalize(sum);
    return glm::trunc(unit * 32767.0);
}

// From grid units to the unit square's: normals scale by the inverse of the points' scale.
glm::dvec3 toUnitNormal(const Grid& g, const glm::dvec3& gridNormal) { return gridNormal * g.scale(); }

glm::dvec3 smoothNormal(const Grid& g, const glm::dvec3& p) {
    const int x = std::clamp(int(p.x), 0, g.columns - 2), z = std::clamp(int(p.z), 0, g.rows - 2);
    const double u = p.x - x, v = p.z - z;
    // POV-Ray blends the four corner normals after carrying each to the scene and normalising it;
    // here they are normalised in the unit square's space, the nearest this space can come.
    const auto corner = [&](int dx, int dz) { return glm::normalize(toUnitNormal(g, vertexNormal(g, x + dx, z + dz))); };
    return (1 - v) * ((1 - u) * corner(0, 0) + u * corner(1, 0)) + v * ((1 - u) * corner(0, 1) + u * corner(1, 1));
}

// The ray in grid units and the stretch of it inside the field's box.
struct Walk {
    Ray ray;
    double enter, exit;
};

bool clipToBox(const Grid& g, const Ray& unitRay, Walk& walk) {
    const glm::dvec3 s = g.scale();
    walk.ray = {unitRay.origin * s, unitRay.direction * s};
    const glm::dvec3 lo(0.0, g.water, 0.0), hi(g.columns - 1.0, kStepsPerUnit, g.rows - 1.0);
    double t0 = -INFINITY, t1 = INFINITY;
    for (int axis = 0; axis < 3; ++axis) {
        const double o = walk.ray.origin[axis], d = walk.ray.direction[axis];
        if (std::abs(d) < kParallel) {
            if (o < lo[axis] || o > hi[axis]) return false;
            continue;
        }
        double a = (lo[axis] - o) / d, b = (hi[axis] - o) / d;
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a), t1 = std::min(t1, b);
    }
    t0 = std::max(t0, kNearest);
    if (t0 > t1) return false;
    walk.enter = t0, walk.exit = t1;
    return true;
}

// One triangle: its crossing, if it lies in the box's stretch and within the triangle (with POV-Ray's
// tolerance). `upper` picks which side of the diagonal counts.
bool facetHit(const Facet& f, bool upper, int x, int z, const Walk& w, double& t) {
    const double slope = glm::dot(f.normal, w.ray.direction);
    if (std::abs(slope) <= kParallel) return false;
    t = glm::dot(f.normal, f.corner - w.ray.origin) / slope;
    if (t < w.enter || t > w.exit) return false;
    const double s = w.ray.origin.x + t * w.ray.direction.x - x, r = w.ray.origin.z + t * w.ray.direction.z - z;
    if (upper) return s <= 1 + kEdgeTolerance && r <= 1 + kEdgeTolerance && s + r >= 1 - kEdgeTolerance;
    return s >= -kEdgeTolerance && r >= -kEdgeTolerance && s + r <= 1 + kEdgeTolerance;
}

// Tests the cells under the ray in order from the box's entry; `visit(t, normal)` gets each crossing
// (normal in the unit square's space) and returns whether to go on after the cell.
template <typename Visit>
void walkCells(const HeightField& field, const Ray& unitRay, Visit&& visit) {
    const HeightGrid* heights;
    if (!gridOf(field, heights)) return;
    const Grid g = makeGrid(*heights, field);
    Walk w;
    if (!clipToBox(g, unitRay, w)) return;
    const glm::dvec3 start = w.ray.at(w.enter);
    int cell[2] = {std::clamp(int(std::floor(start.x)), 0, g.columns - 2), std::clamp(int(std::floor(start.z)), 0, g.rows - 2)};
    const int last[2] = {g.columns - 2, g.rows - 2};
    const double origin[2] = {w.ray.origin.x, w.ray.origin.z}, direction[2] = {w.ray.direction.x, w.ray.direction.z};
    double next[2], delta[2];
    int step[2];
    for (int a = 0; a < 2; ++a) {
        if (std::abs(direction[a]) < kParallel) {
            next[a] = delta[a] = INFINITY, step[a] = 0;
            continue;
        }
        step[a] = direction[a] > 0 ? 1 : -1;
        next[a] = (cell[a] + (step[a] > 0 ? 1 : 0) - origin[a]) / direction[a];
        delta[a] = std::abs(1.0 / direction[a]);
    }
    // How long the ray takes to cross a tolerance's width, along x and z together.
    double toleranceSpan = 0.0;
    for (const double d : delta)
        if (std::isfinite(d)) toleranceSpan += 2 * d;
    double cellEnter = w.enter;
    for (;;) {
        const double cellExit = std::min({next[0], next[1], w.exit});
        const int x = cell[0], z = cell[1];
        const double y1 = g.at(x, z), y2 = g.at(x + 1, z), y3 = g.at(x, z + 1), y4 = g.at(x + 1, z + 1);
        const double rayY0 = w.ray.origin.y + cellEnter * w.ray.direction.y;
        const double rayY1 = w.ray.origin.y + cellExit * w.ray.direction.y;
        // Crossings count up to a tolerance's width outside the cell, where the ray's height differs.
        const double margin = kBoxMargin + std::abs(w.ray.direction.y) * kEdgeTolerance * toleranceSpan;
        bool found = false;
        if (std::min(rayY0, rayY1) - margin <= std::max({y1, y2, y3, y4}) &&
            std::max(rayY0, rayY1) + margin >= std::min({y1, y2, y3, y4})) {
            for (const bool upper : {false, true}) {
                const Facet f = upper ? upperFacet(g, x, z) : lowerFacet(g, x, z);
                double t;
                if (!facetHit(f, upper, x, z, w, t)) continue;
                const glm::dvec3 normal = field.smooth ? smoothNormal(g, w.ray.at(t)) : toUnitNormal(g, f.normal);
                found |= visit(t, normal);
            }
        }
        if (found || cellExit >= w.exit) return;
        const int a = next[0] <= next[1] ? 0 : 1;
        cell[a] += step[a];
        if (cell[a] < 0 || cell[a] > last[a]) return;
        cellEnter = next[a];
        next[a] += delta[a];
    }
}

}  // namespace

void heightFieldHits(const HeightField& field, const Ray& ray, double lo, double hi, std::vector<LocalHit>& hits) {
    walkCells(field, ray, [&](double t, const glm::dvec3& normal) {
        if (t > lo && t < hi) hits.push_back({t, normal});
        return false;
    });
}

bool heightFieldNearestHit(const HeightField& field, const Ray& ray, double lo, double hi, LocalHit& nearest) {
    bool any = false;
    walkCells(field, ray, [&](double t, const glm::dvec3& normal) {
        if (!(t > lo && t < hi)) return false;
        if (!any || t < nearest.distance) nearest = {t, normal};
        any = true;
        return true;
    });
    return any;
}

bool heightFieldInside(const HeightField& field, const glm::dvec3& point) {
    const HeightGrid* heights;
    if (!gridOf(field, heights)) return false;
    const Grid g = makeGrid(*heights, field);
    const glm::dvec3 p = point * g.scale();
    if (p.x < 0 || p.x >= g.columns - 1.0 || p.z < 0 || p.z >= g.rows - 1.0) return false;
    if (p.y < g.water) return true;
    const int x = std::clamp(int(p.x), 0, g.columns - 2), z = std::clamp(int(p.z), 0, g.rows - 2);
    // Below the water level the surface is the water's plane.
    const auto height = [&](int dx, int dz) { return std::max(g.at(x + dx, z + dz), g.water); };
    glm::dvec3 corner, normal;
    if ((p.x - x) + (p.z - z) < 1.0) {
        const double y1 = height(0, 0), y2 = height(1, 0), y3 = height(0, 1);
        corner = {double(x), y1, double(z)}, normal = {y1 - y2, 1.0, y1 - y3};
    } else {
        const double y4 = height(1, 1), y3 = height(0, 1), y2 = height(1, 0);
        corner = {x + 1.0, y4, z + 1.0}, normal = {y3 - y4, 1.0, y2 - y4};
    }
    return glm::dot(p, normal) < glm::dot(corner, normal);
}

BoundingBox heightFieldBox(const HeightField& field) {
    const HeightGrid* heights;
    if (!gridOf(field, heights)) return {glm::dvec3(0.0), glm::dvec3(1.0)};
    const Grid g = makeGrid(*heights, field);
    double lowest = INFINITY, highest = -INFINITY;
    for (int z = 0; z < g.rows; ++z)
        for (int x = 0; x < g.columns; ++x) lowest = std::min(lowest, g.at(x, z)), highest = std::max(highest, g.at(x, z));
    const double bottom = std::max(lowest, field.waterLevel * kStepsPerUnit) - kBoxMargin;
    return {{0.0, bottom / kStepsPerUnit, 0.0}, {1.0, (highest + kBoxMargin) / kStepsPerUnit, 1.0}};
}

}  // namespace povtrace
