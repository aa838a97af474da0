#pragma once
// Scene objects built in code rather than parsed: what the geometry tests start from.

#include "scene/scene.h"

#include <utility>
#include <vector>

namespace povtrace {

// `shape` placed by `transform`.
inline SceneObject object(Shape shape, Transform transform = {}) {
    SceneObject o;
    o.shape = std::move(shape);
    o.transform = transform;
    return o;
}

// A CSG of `kind` over `children`, placed by `transform`.
inline SceneObject csg(CsgKind kind, std::vector<SceneObject> children, Transform transform = {}) {
    Csg c;
    c.kind = kind;
    c.children = std::move(children);
    return object(std::move(c), transform);
}

}  // namespace povtrace
