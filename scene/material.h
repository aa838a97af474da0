#pragma once
// material { [texture ...] [interior_texture ...] [interior { }] }: an object's appearance, outside and in,
// declared as one.

#include "scene/boxed.h"
#include "scene/interior.h"
#include "scene/texture.h"

#include <optional>

namespace povtrace {

struct Material {
    std::optional<Texture> texture;
    Boxed<Texture> interiorTexture;
    Boxed<Interior> interior;
};

}  // namespace povtrace
