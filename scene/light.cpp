#include "scene/light.h"

#include "scene/scene.h"

namespace povtrace {

void transformLight(LightSource& light, const Transform& transform) {
    light.position = transform.point(light.position);
    light.pointAt = transform.point(light.pointAt);
    light.area.axis1 = transform.direction(light.area.axis1);
    light.area.axis2 = transform.direction(light.area.axis2);
    for (auto* attached : {&light.looksLike, &light.projectedThrough}) {
        if (!*attached) continue;
        SceneObject moved = **attached;
        moved.transform = moved.transform.then(transform);
        *attached = std::make_shared<const SceneObject>(std::move(moved));
    }
}

}  // namespace povtrace
