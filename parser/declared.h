#pragma once
// Scene things that an identifier can name: `#declare Ball = sphere { ... }` and the like.

#include "scene/atmosphere.h"
#include "scene/function.h"
#include "scene/material.h"
#include "scene/scene.h"
#include "scene/spline.h"

#include <memory>
#include <string>
#include <variant>

namespace povtrace {

// `#declare D = density { }`: a medium's density, which is a pigment, kept apart from pigments
// because POV-Ray takes each only where its own kind goes.
struct Density {
    Pigment pigment;
};

struct DeclaredThing {
    std::variant<SceneObject, LightSource, Texture, Pigment, Finish, Camera, Transform,
                 std::shared_ptr<const Function>, std::shared_ptr<const VectorFunction>,
                 std::shared_ptr<const Spline>, Fog, Normal, Interior, Media, Density, Material, ColorMap,
                 PigmentMap, DensityMap, NormalMap, SlopeMap, TextureMap, Rainbow, SkySphere>
        thing;

    // "object", "light_source", "texture", ...: what a message calls it.
    std::string kindName() const {
        static constexpr const char* names[] = {
            "object",      "light_source", "texture",    "pigment",     "finish",     "camera",
            "transform",   "function",     "vector function", "spline",  "fog",        "normal",
            "interior",    "media",        "density",    "material",    "color_map",  "pigment_map",
            "density_map", "normal_map",   "slope_map",  "texture_map", "rainbow",    "sky_sphere"};
        static_assert(std::size(names) == std::variant_size_v<decltype(thing)>);
        return names[thing.index()];
    }
};

}  // namespace povtrace
