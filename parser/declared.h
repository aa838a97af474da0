#pragma once
// Scene things that an identifier can name: `#declare Ball = sphere { ... }` and the like.

#include "scene/function.h"
#include "scene/scene.h"
#include "scene/spline.h"

#include <memory>
#include <string>
#include <variant>

namespace povtrace {

// Something declared that the scene model does not hold yet (a color_map, a fog...):
// its block was read, and it is remembered by the keyword that made it.
struct UnmodelledThing {
    std::string keyword;
};

struct DeclaredThing {
    std::variant<SceneObject, LightSource, Texture, Pigment, Finish, Camera, Transform,
                 std::shared_ptr<const Function>, std::shared_ptr<const VectorFunction>,
                 std::shared_ptr<const Spline>, UnmodelledThing>
        thing;

    // "object", "light_source", "texture", ...: what a message calls it.
    std::string kindName() const {
        if (const auto* unmodelled = std::get_if<UnmodelledThing>(&thing)) return unmodelled->keyword;
        static constexpr const char* names[] = {"object", "light_source", "texture", "pigment", "finish", "camera", "transform",
                                                "function", "vector function", "spline"};
        return names[thing.index()];
    }
};

}  // namespace povtrace
