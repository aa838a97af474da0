#include "scene/texture_transform.h"

namespace povtrace {

// Only the patterns themselves move: what a map holds is looked up at the point its owner's pattern
// was looked up at, after that pattern's warps, so it moves with its owner already.

void transformPigment(Pigment& pigment, const Transform& step) { pigment.pattern.warps.edit().transform(step); }

void transformNormal(Normal& normal, const Transform& step) { normal.pattern.warps.edit().transform(step); }

void transformTexture(Texture& texture, const Transform& step) {
    if (texture.isPlain()) {
        transformPigment(texture.pigment, step);
        if (texture.normal) transformNormal(*texture.normal, step);
    } else {
        texture.pattern.warps.edit().transform(step);
    }
    for (Texture& layer : texture.layersAbove) transformTexture(layer, step);
}

void transformMedia(Media& media, const Transform& step) {
    for (Pigment& density : media.densities) transformPigment(density, step);
}

void transformInterior(Interior& interior, const Transform& step) {
    for (Media& media : interior.media) transformMedia(media, step);
}

}  // namespace povtrace
