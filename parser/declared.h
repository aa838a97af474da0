#pragma once
// Scene things that an identifier can name: `#declare Ball = sphere { ... }` and the like.

#include "scene/scene.h"

#include <string>
#include <variant>

namespace povtrace {

struct DeclaredThing {
    std::variant<SceneObject, LightSource, Texture, Pigment, Finish, Camera, Transform> thing;

    // "object", "light_source", "texture", ...: what a message calls it.
    std::string kindName() const {
        static constexpr const char* names[] = {"object", "light_source", "texture", "pigment", "finish", "camera", "transform"};
        return names[thing.index()];
    }
};

}  // namespace povtrace
