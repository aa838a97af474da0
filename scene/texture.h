#pragma once
// Surface appearance. A plain texture is a pigment (what colour), a normal (how the surface seems to
// bend) and a finish (how it answers light). A patterned texture picks, by a pattern's value, from a
// texture map; tiles and material_map are patterned textures too. Several texture { } in a row are
// layers, each drawn over the ones before.

#include "scene/boxed.h"
#include "scene/blend_map.h"
#include "scene/finish.h"
#include "scene/normal.h"
#include "scene/pattern.h"
#include "scene/pigment.h"

#include <memory>
#include <optional>
#include <vector>

namespace povtrace {

struct Texture;

// texture_map { [V TEXTURE_BODY] ... }, a list after checker and the like, tiles (entry 1 the first
// tile, entry 0 tile2, as in POV-Ray), or material_map's textures at 0, 1, 2...
struct TextureMap {
    std::vector<BlendMapEntry<std::shared_ptr<const Texture>>> entries;
};

struct Texture {
    // Plain, or the pattern of a patterned texture.
    Pattern pattern = makePattern(PatternKind::Plain);
    Pigment pigment;
    Boxed<Normal> normal;  // none: the surface's own normal
    Finish finish;
    TextureMap map;  // patterned textures
    // Layers drawn over this one, lowest first.
    std::vector<Texture> layersAbove;

    bool isPlain() const { return pattern.kind == PatternKind::Plain; }
    // The layer drawn on top: the one that pigment { }, normal { } and finish { } after it change.
    Texture& top() { return layersAbove.empty() ? *this : layersAbove.back(); }
    const Texture& top() const { return layersAbove.empty() ? *this : layersAbove.back(); }
};

}  // namespace povtrace
