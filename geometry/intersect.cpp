#include "geometry/intersect.h"
#include "geometry/scratch_hits.h"
#include "geometry/shape_hits.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace povtrace {

namespace {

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

// Whether the object's inside changes only where a ray crosses one of the surfaces hitsOf finds: a
// closed solid, or CSG of them, neither clipped nor bounded. (An open cylinder, a disc or a clip
// lets a ray pass from outside to inside with no hit.)
bool insideChangesOnlyAtHits(const SceneObject& object) {
    if (!object.clippedBy.empty() || !object.boundedBy.empty()) return false;
    const Shape& shape = object.shape;
    if (const auto* csg = std::get_if<Csg>(&shape))
        return std::all_of(csg->children.begin(), csg->children.end(), insideChangesOnlyAtHits);
    if (const auto* cylinder = std::get_if<Cylinder>(&shape)) return !cylinder->open;
    if (const auto* cone = std::get_if<Cone>(&shape)) return !cone->open;
    return std::holds_alternative<Sphere>(shape) || std::holds_alternative<Box>(shape) ||
           std::holds_alternative<Plane>(shape) || std::holds_alternative<Torus>(shape) ||
           std::holds_alternative<Quadric>(shape);
}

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
        hitsOf(child, ray, lo, hi, inverted || subtracted, hits);
        // An intersection lies within every child and a difference within its first: a ray that
        // crosses no surface of such a child and starts outside it meets nothing of the CSG, and the
        // other children need no testing. (POV-Ray tests them all; the hits kept are the same.)
        const bool within = kind == CsgKind::Intersection || (kind == CsgKind::Difference && i == 0);
        if (within && hits.size() == first && insideChangesOnlyAtHits(child) && !inside(child, ray.at(lo))) {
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
    ScratchHits<SurfaceHit> scratch;
    std::vector<SurfaceHit>& hits = *scratch;
    allHits(object, ray, minDistance, maxDistance, hits);
    if (hits.empty()) return std::nullopt;
    return *std::min_element(hits.begin(), hits.end(),
                             [](const SurfaceHit& a, const SurfaceHit& b) { return a.distance < b.distance; });
}

bool inside(const SceneObject& object, const glm::dvec3& point) {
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
