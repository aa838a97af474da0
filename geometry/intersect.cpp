#include "geometry/intersect.h"
#include "geometry/csg_child_boxes.h"
#include "geometry/scratch_hits.h"
#include "geometry/shape_hits.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <limits>

namespace povtrace {

namespace {

// Child i's box, or null where the CSG's boxes were never worked out (a CSG not placed in a scene).
const CsgChildBox* childBox(const Csg& csg, std::size_t i) {
    return csg.childBoxes.size() == csg.children.size() ? &csg.childBoxes[i] : nullptr;
}

// The least distance at which the ray, in the CSG's space, may meet child i between lo and hi
// (infinity: never), as its box tells.
double childEntry(const Csg& csg, std::size_t i, const Ray& ray, double lo, double hi) {
    const CsgChildBox* box = childBox(csg, i);
    return box ? boxEntry(*box, ray, lo, hi) : lo;
}

bool closedSolidChild(const Csg& csg, std::size_t i) {
    const CsgChildBox* box = childBox(csg, i);
    return box ? box->closedSolid : insideChangesOnlyAtHits(csg.children[i]);
}

// Whether the point on child `skip`'s surface lies where a CSG of this kind keeps surface: anywhere
// for a union, inside every other child for an intersection, outside every other child for a merge.
// For a difference the children after the first count inverted.
bool csgKeeps(const Csg& csg, CsgKind kind, std::size_t skip, const glm::dvec3& p) {
    if (kind == CsgKind::Union) return true;
    for (std::size_t j = 0; j < csg.children.size(); ++j) {
        if (j == skip) continue;
        const bool in = inside(csg.children[j], p);
        switch (kind) {
        case CsgKind::Union: return true;
        case CsgKind::Merge: if (in) return false; break;
        case CsgKind::Intersection: if (!in) return false; break;
        case CsgKind::Difference: if (j == 0 ? !in : in) return false; break;
        }
    }
    return true;
}

void hitsOf(const SceneObject& object, const Ray& ray, double lo, double hi, bool inverted, std::vector<SurfaceHit>& hits);

// insideChangesOnlyAtHits' answer by shape (intersect.h).
struct ClosedSolid {
    bool operator()(const Csg& csg) const;
    bool operator()(const Cylinder& cylinder) const { return !cylinder.open; }
    bool operator()(const Cone& cone) const { return !cone.open; }
    bool operator()(const Sphere&) const { return true; }
    bool operator()(const Box&) const { return true; }
    bool operator()(const Plane&) const { return true; }
    bool operator()(const Torus&) const { return true; }
    bool operator()(const Quadric&) const { return true; }
    template <typename Other>
    bool operator()(const Other&) const { return false; }
};

// The hits in the object's own space, normals there too. `inverted`: the object lies inside an odd or
// even number of inversions, at least one (subtracted by a difference, or given `inverse`). POV-Ray
// turns an inverted union into the intersection of its inverted children (De Morgan), which keeps a
// child's surface only outside the other children: an inverted union loses its inner surfaces, as a
// merge does, and stays that way however often it is inverted again.
//
// Hits are appended to `hits` and then weeded and moved there, level by level, so that none is
// copied from list to list on its way up.
void localHits(const SceneObject& object, const Ray& ray, double lo, double hi, bool inverted,
               std::vector<SurfaceHit>& hits) {
    const auto* csg = std::get_if<Csg>(&object.shape);
    if (!csg) {
        ScratchHits<LocalHit> found;
        shapeHits(object.shape, ray, lo, hi, *found);
        for (const LocalHit& hit : *found)
            hits.push_back({hit.distance, hit.normal, &object, hit.element, ray.at(hit.distance), hit.parameters});
        return;
    }
    const CsgKind kind = csg->kind == CsgKind::Union && inverted ? CsgKind::Merge : csg->kind;
    const std::size_t start = hits.size();
    for (std::size_t i = 0; i < csg->children.size(); ++i) {
        const SceneObject& child = csg->children[i];
        const bool subtracted = csg->kind == CsgKind::Difference && i > 0;
        const std::size_t first = hits.size();
        if (childEntry(*csg, i, ray, lo, hi) != INFINITY) hitsOf(child, ray, lo, hi, inverted || subtracted, hits);
        // An intersection lies within every child and a difference within its first: a ray that
        // crosses no surface of such a child and starts outside it meets nothing of the CSG, and the
        // other children need no testing. (POV-Ray tests them all; the hits kept are the same.)
        const bool within = kind == CsgKind::Intersection || (kind == CsgKind::Difference && i == 0);
        if (within && hits.size() == first && closedSolidChild(*csg, i) && !inside(child, ray.at(lo))) {
            hits.resize(start);
            return;
        }
        std::size_t kept = first;
        for (std::size_t j = first; j < hits.size(); ++j) {
            SurfaceHit& hit = hits[j];
            if (!csgKeeps(*csg, kind, i, ray.at(hit.distance))) continue;
            // The subtracted children's surfaces face into them.
            if (subtracted) hit.normal = -hit.normal;
            if (kept != j) hits[kept] = hit;  // most are kept where they are
            ++kept;
        }
        hits.resize(kept);
    }
}

// POV-Ray's Ray_In_Bound: a ray that neither meets one of the object's bounded_by objects (anywhere
// along it, beyond POV-Ray's MIN_ISECT_DEPTH) nor starts inside it passes the object by, even where the
// object reaches out of its bound.
bool passesBounds(const SceneObject& object, const Ray& local) {
    constexpr double kMinHitDepth = 1e-4;
    for (const SceneObject& bound : object.boundedBy) {
        if (!fullyIntersectable(bound)) continue;  // a bound the geometry cannot test yet bounds nothing
        if (!nearestHit(bound, local, kMinHitDepth, INFINITY) && !inside(bound, local.origin)) return false;
    }
    return true;
}

// The ray in the object's own space; as it is where nothing moves the object, as in POV-Ray, which
// keeps no transformation for such an object.
Ray inObjectSpace(const SceneObject& object, const Ray& ray) {
    if (object.transform.isIdentity()) return ray;
    return {object.transform.inversePoint(ray.origin), object.transform.inverseDirection(ray.direction)};
}

// A hit's normal in the object's parent space: through the transformation, unit length, flipped by
// `inverse`. Left alone where nothing moves it, so that it keeps the signs of its zeros, as
// POV-Ray's does.
glm::dvec3 worldNormal(const SceneObject& object, const glm::dvec3& local) {
    glm::dvec3 normal = object.transform.isIdentity() ? local : object.transform.normal(local);
    const double length = glm::length(normal);
    if (length > 0) normal /= length;
    return object.inverse ? -normal : normal;
}

}  // namespace

namespace {

void hitsOf(const SceneObject& object, const Ray& ray, double minDistance, double maxDistance, bool inverted,
            std::vector<SurfaceHit>& hits) {
    const Ray local = inObjectSpace(object, ray);
    if (!object.boundedBy.empty() && !passesBounds(object, local)) return;
    const std::size_t first = hits.size();
    localHits(object, local, minDistance, maxDistance, inverted || object.inverse, hits);
    std::size_t kept = first;
    for (std::size_t j = first; j < hits.size(); ++j) {
        SurfaceHit& hit = hits[j];
        if (!object.clippedBy.empty()) {
            const glm::dvec3 p = local.at(hit.distance);
            const bool inClip = std::all_of(object.clippedBy.begin(), object.clippedBy.end(),
                                            [&](const SceneObject& clip) { return inside(clip, p); });
            if (!inClip) continue;
        }
        hit.normal = worldNormal(object, hit.normal);
        if (kept != j) hits[kept] = hit;  // most are kept where they are
        ++kept;
    }
    hits.resize(kept);
}

// ---- The nearest hit alone
//
// The nearest hit of a CSG is the first of the nearest in the list hitsOf would make, and that list
// is each child's list in turn, weeded level by level. So the nearest is also found child by child:
// a primitive's hits are taken nearest first and each is put to every level above it (the CSG keeping
// the child's surface there, the clipping objects), and the first that all keep wins; the hits
// beyond it, and every child's hits beyond the nearest kept so far, are never tested for insideness.
// Of hits at the same distance the one earlier in hitsOf's list wins, as min_element would take it.

// One level above the primitive being searched, tested in that level's own space: a CSG keeping its
// child `child`'s surface (not for a union, which keeps all), or an object's clipping objects.
struct Level {
    const Level* above;
    int depth;  // 0 at the top, one more for each level below
    const Ray* ray;
    const Csg* csg;  // null: a clipping level
    CsgKind kind;
    std::size_t child;
    const SceneObject* clipped;
};

constexpr int kAccepted = -1;
constexpr int kNoneRejected = std::numeric_limits<int>::max();

// The depth of the level that drops the hit at distance t, or kAccepted where every level keeps it.
int rejectingDepth(const Level* level, double t) {
    for (; level; level = level->above) {
        const glm::dvec3 p = level->ray->at(t);
        const bool kept = level->csg ? csgKeeps(*level->csg, level->kind, level->child, p)
                                     : std::all_of(level->clipped->clippedBy.begin(), level->clipped->clippedBy.end(),
                                                   [&](const SceneObject& clip) { return inside(clip, p); });
        if (!kept) return level->depth;
    }
    return kAccepted;
}

int depthOf(const Level* level) { return level ? level->depth : -1; }

// One search: the distances it looks between (as hitsOf's lo and hi: the primitives' hits are found
// in the same span, whatever the bound, so that they come out the same) and a list for the hits of
// one primitive at a time, which nothing below the primitive uses.
struct Query {
    double lo, hi;
    std::vector<LocalHit>& scratch;
};

// What a search of one object found; the hit itself is written to the caller's SurfaceHit.
struct Search {
    bool found = false;  // a hit nearer than the bound that every level keeps; normal in the object's parent space
    bool empty = false;  // the object's list (hitsOf's) is empty for sure
    // The least depth of the levels that dropped the hits tested (kAccepted once one is found). Where
    // it is no deeper than the levels above the object, one of the object's hits got past the object's
    // own levels, and its list is not empty.
    int rejectedAt = kNoneRejected;
};

Search nearestOf(const SceneObject& object, const Ray& ray, const Query& query, double below, bool inverted,
                 const Level* above, SurfaceHit& hit);

// Whether the object's list, as hitsOf makes it in (query.lo, query.hi), is empty, after a search of
// its hits nearer than `below` that found none and saw none get past the object's own levels. Where
// nothing bounded the search it tested every hit; otherwise the object's hits are listed again.
bool listEmpty(const Search& search, const SceneObject& object, const Ray& ray, const Query& query, double below,
               bool inverted) {
    if (search.empty || below >= query.hi) return true;
    ScratchHits<SurfaceHit> listed;
    hitsOf(object, ray, query.lo, query.hi, inverted, *listed);
    return listed->empty();
}

// The nearest of the primitive's hits nearer than `below` that every level keeps.
Search nearestOfPrimitive(const SceneObject& object, const Ray& local, const Query& query, double below,
                          const Level* levels, SurfaceHit& out) {
    std::vector<LocalHit>& found = query.scratch;
    found.clear();
    shapeHits(object.shape, local, query.lo, query.hi, found);
    Search result;
    if (found.empty()) {
        result.empty = true;
        return result;
    }
    // Nearest first, ties in list order. Most primitives give two hits or fewer.
    std::size_t order[8];
    std::vector<std::size_t> many;
    std::size_t* sorted = order;
    if (found.size() > 8) {
        many.resize(found.size());
        sorted = many.data();
    }
    std::size_t count = 0;
    for (std::size_t j = 0; j < found.size(); ++j) {
        if (!(found[j].distance < below)) continue;
        std::size_t k = count++;
        for (; k > 0 && found[sorted[k - 1]].distance > found[j].distance; --k) sorted[k] = sorted[k - 1];
        sorted[k] = j;
    }
    for (std::size_t k = 0; k < count; ++k) {
        const LocalHit& hit = found[sorted[k]];
        const int depth = rejectingDepth(levels, hit.distance);
        if (depth != kAccepted) {
            result.rejectedAt = std::min(result.rejectedAt, depth);
            continue;
        }
        result.found = true;
        result.rejectedAt = kAccepted;
        out = {hit.distance, hit.normal, &object, hit.element, local.at(hit.distance), hit.parameters};
        return result;
    }
    return result;
}

// The CSG's nearest kept hit, child by child, as localHits lists them.
Search nearestOfCsg(const Csg& csg, const Ray& local, const Query& query, double below, bool inverted,
                    const Level* above, SurfaceHit& out) {
    const CsgKind kind = csg.kind == CsgKind::Union && inverted ? CsgKind::Merge : csg.kind;
    // localHits' shortcut below drops what the children before found, and an intersection may take
    // it after a child has found a hit: the caller's hit is put back then. (A difference takes it at
    // its first child only, before anything is found.)
    std::optional<SurfaceHit> before;
    if (kind == CsgKind::Intersection) before = out;
    Search best;
    bool allEmpty = true;
    Level level{above, depthOf(above) + 1, &local, &csg, kind, 0, nullptr};
    const Level* levels = kind == CsgKind::Union ? above : &level;
    for (std::size_t i = 0; i < csg.children.size(); ++i) {
        const SceneObject& child = csg.children[i];
        const bool subtracted = csg.kind == CsgKind::Difference && i > 0;
        level.child = i;
        const double bound = best.found ? out.distance : below;
        // Most children are primitives that nothing clips or bounds: straight to their hits.
        Search found;
        const double entry = childEntry(csg, i, local, query.lo, query.hi);
        if (entry == INFINITY) {
            found.empty = true;  // as the child's own search would find it
        } else if (entry >= bound) {
            // Its hits all lie beyond the nearest so far: the search would test none of them.
        } else if (child.clippedBy.empty() && child.boundedBy.empty() && !std::holds_alternative<Csg>(child.shape)) {
            found = child.transform.isIdentity()
                        ? nearestOfPrimitive(child, local, query, bound, levels, out)
                        : nearestOfPrimitive(child, inObjectSpace(child, local), query, bound, levels, out);
            if (found.found) out.normal = worldNormal(child, out.normal);
        } else {
            found = nearestOf(child, local, query, bound, inverted || subtracted, levels, out);
        }
        // localHits' shortcut: a child that every kept surface lies within, which the ray starts
        // outside and never crosses, leaves the CSG nothing.
        const bool within = kind == CsgKind::Intersection || (kind == CsgKind::Difference && i == 0);
        if (within && !found.found && found.rejectedAt > depthOf(levels) && closedSolidChild(csg, i) &&
            !inside(child, local.at(query.lo)) && listEmpty(found, child, local, query, bound, inverted || subtracted)) {
            if (before) out = *before;
            Search none;
            none.empty = true;
            return none;
        }
        allEmpty = allEmpty && found.empty;
        best.rejectedAt = std::min(best.rejectedAt, found.rejectedAt);
        if (!found.found) continue;
        if (subtracted) out.normal = -out.normal;
        best.found = true;
    }
    best.empty = !best.found && allEmpty;
    return best;
}

// The search of the object's shape in its own space, `levels` above it.
Search nearestOfShape(const SceneObject& object, const Ray& local, const Query& query, double below, bool inverted,
                      const Level* levels, SurfaceHit& out) {
    if (const auto* csg = std::get_if<Csg>(&object.shape))
        return nearestOfCsg(*csg, local, query, below, inverted || object.inverse, levels, out);
    return nearestOfPrimitive(object, local, query, below, levels, out);
}

// The same for a clipped object, its clipping objects one level more.
Search nearestOfClipped(const SceneObject& object, const Ray& local, const Query& query, double below, bool inverted,
                        const Level* above, SurfaceHit& out) {
    const Level clipping{above, depthOf(above) + 1, &local, nullptr, CsgKind::Union, 0, &object};
    Search found = nearestOfShape(object, local, query, below, inverted, &clipping, out);
    // Clipping may leave the list empty where the shape's was not.
    found.empty = false;
    return found;
}

// hitsOf's nearest kept hit nearer than `below`, its normal carried up as hitsOf carries it. `out`
// is written only where one is found.
Search nearestOf(const SceneObject& object, const Ray& ray, const Query& query, double below, bool inverted,
                 const Level* above, SurfaceHit& out) {
    Ray moved;
    const Ray* local = &ray;
    if (!object.transform.isIdentity()) {
        moved = inObjectSpace(object, ray);
        local = &moved;
    }
    if (!object.boundedBy.empty() && !passesBounds(object, *local)) {
        Search none;
        none.empty = true;
        return none;
    }
    Search found = object.clippedBy.empty() ? nearestOfShape(object, *local, query, below, inverted, above, out)
                                            : nearestOfClipped(object, *local, query, below, inverted, above, out);
    if (found.found) out.normal = worldNormal(object, out.normal);
    return found;
}

}  // namespace

void allHits(const SceneObject& object, const Ray& ray, double minDistance, double maxDistance,
             std::vector<SurfaceHit>& hits) {
    hitsOf(object, ray, minDistance, maxDistance, false, hits);
}

std::optional<SurfaceHit> nearestHit(const SceneObject& object, const Ray& ray, double minDistance, double maxDistance) {
    // A plain primitive, the common case, straight to its nearest hit: no lists of every hit.
    if (!std::holds_alternative<Csg>(object.shape) && object.boundedBy.empty() && object.clippedBy.empty()) {
        const Ray local = inObjectSpace(object, ray);
        LocalHit hit;
        if (!shapeNearestHit(object.shape, local, minDistance, maxDistance, hit)) return std::nullopt;
        return SurfaceHit{hit.distance, worldNormal(object, hit.normal), &object, hit.element, local.at(hit.distance),
                          hit.parameters};
    }
    ScratchHits<LocalHit> scratch;
    const Query query{minDistance, maxDistance, *scratch};
    SurfaceHit hit;
    if (!nearestOf(object, ray, query, maxDistance, false, nullptr, hit).found) return std::nullopt;
    return hit;
}

namespace {

bool insideCsgOrClipped(const SceneObject& object, const glm::dvec3& point) {
    const glm::dvec3 p = object.transform.isIdentity() ? point : object.transform.inversePoint(point);
    bool in = false;
    if (const auto* csg = std::get_if<Csg>(&object.shape)) {
        const auto& c = csg->children;
        auto childInside = [&](const SceneObject& child) { return inside(child, p); };
        switch (csg->kind) {
        case CsgKind::Union:
        case CsgKind::Merge: in = std::any_of(c.begin(), c.end(), childInside); break;
        case CsgKind::Intersection: in = std::all_of(c.begin(), c.end(), childInside); break;
        case CsgKind::Difference:
            in = !c.empty() && inside(c[0], p) && std::none_of(c.begin() + 1, c.end(), childInside);
            break;
        }
    } else {
        in = shapeInside(object.shape, p);
    }
    for (const SceneObject& clip : object.clippedBy) in = in && inside(clip, p);
    return in != object.inverse;
}

}  // namespace

bool inside(const SceneObject& object, const glm::dvec3& point) {
    // A primitive, the common case (CSG asks each child), without the recursion's bookkeeping.
    if (object.clippedBy.empty() && !std::holds_alternative<Csg>(object.shape)) {
        const glm::dvec3 p = object.transform.isIdentity() ? point : object.transform.inversePoint(point);
        return shapeInside(object.shape, p) != object.inverse;
    }
    return insideCsgOrClipped(object, point);
}

bool insideChangesOnlyAtHits(const SceneObject& object) {
    if (!object.clippedBy.empty() || !object.boundedBy.empty()) return false;
    return std::visit(ClosedSolid{}, object.shape);
}

namespace {

bool ClosedSolid::operator()(const Csg& csg) const {
    return std::all_of(csg.children.begin(), csg.children.end(), insideChangesOnlyAtHits);
}

}  // namespace

bool fullyIntersectable(const SceneObject& object) {
    const auto* csg = std::get_if<Csg>(&object.shape);
    const bool self = csg ? std::all_of(csg->children.begin(), csg->children.end(), fullyIntersectable)
                          : hasSurface(object.shape);
    return self && std::all_of(object.clippedBy.begin(), object.clippedBy.end(), fullyIntersectable);
}

bool renderable(const Shape& shape) { return hasSurface(shape); }

bool renderable(const SceneObject& object) {
    const auto* csg = std::get_if<Csg>(&object.shape);
    auto all = [](const std::vector<SceneObject>& list) {
        return std::all_of(list.begin(), list.end(), [](const SceneObject& o) { return renderable(o); });
    };
    return (csg ? all(csg->children) : renderable(object.shape)) && all(object.clippedBy);
}

}  // namespace povtrace
