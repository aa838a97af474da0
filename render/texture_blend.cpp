#include "render/texture_blend.h"

#include "texture/blend_search.h"
#include "texture/image_lookup.h"
#include "texture/pattern_value.h"

namespace povtrace {

TextureLayers layersTopFirst(const Texture& texture) {
    TextureLayers layers;
    for (auto it = texture.layersAbove.rbegin(); it != texture.layersAbove.rend(); ++it) layers.push_back(&*it);
    layers.push_back(&texture);
    return layers;
}

TextureBlend blendAt(const Texture& texture, const glm::dvec3& point, const SurfacePoint& surface, glm::dvec3& local) {
    const auto& entries = texture.map.entries;
    TextureBlend blend;
    if (texture.pattern.kind == PatternKind::UvMapping) {
        // The texture within is looked up at the surface's (u, v), whatever the point.
        local = uvPoint(surface);
        if (!entries.empty()) blend.current = entries[0].item.get();
        return blend;
    }
    local = patternPoint(texture.pattern, point);
    if (entries.empty()) return blend;
    if (texture.pattern.kind == PatternKind::Average) {
        blend.averaged = &texture.map;
        return blend;
    }
    if (texture.pattern.kind == PatternKind::MaterialMap) {
        if (texture.pattern.parameters->image.picture)
            blend.current = entries[std::size_t(materialIndex(texture.pattern.parameters->image, local)) % entries.size()].item.get();
        else
            blend.current = entries.front().item.get();
        return blend;
    }
    const double value = patternValue(texture.pattern, local, {}, &surface);
    const auto neighbours = blendNeighbours(entries, value);
    blend.current = entries[neighbours.second].item.get();
    if (neighbours.first != neighbours.second) {
        blend.previous = entries[neighbours.first].item.get();
        blend.currentWeight = blendFraction(entries, neighbours, value);
    }
    return blend;
}

}  // namespace povtrace
