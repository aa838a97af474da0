#pragma once
// A texture's layers and, for a patterned texture, the textures of its map blended at a point: how
// the tracer and the photon pass alike walk a texture down to its plain layers.

#include "render/small_vector.h"
#include "scene/texture.h"
#include "texture/surface_point.h"

#include <glm/vec3.hpp>

#include <vector>

namespace povtrace {

// The layers of a texture as POV-Ray lists them: the one drawn on top first. Inline for up to four:
// the tracer lists them at every hit.
using TextureLayers = SmallVector<const Texture*, 4>;
TextureLayers layersTopFirst(const Texture& texture);

// The two textures of a patterned texture's map around the pattern's value at `point`, and the
// weight of the first, or, for average, all of the map's textures by their weights; sets `local` to
// the point in the pattern's space, where the entries are looked up.
struct TextureBlend {
    const Texture* previous = nullptr;
    const Texture* current = nullptr;
    double currentWeight = 1.0;
    const TextureMap* averaged = nullptr;

    bool empty() const { return !current && !averaged; }

    // Calls visit(texture, weight) for each texture blended, the weights adding up to 1.
    template <class Visit>
    void forEach(Visit&& visit) const {
        if (averaged) {
            double total = 0.0;
            for (const auto& entry : averaged->entries) total += entry.value;
            for (const auto& entry : averaged->entries)
                if (entry.item) visit(*entry.item, entry.value / total);
            return;
        }
        if (current) visit(*current, previous ? currentWeight : 1.0);
        if (previous) visit(*previous, 1.0 - currentWeight);
    }
};
TextureBlend blendAt(const Texture& texture, const glm::dvec3& point, const SurfacePoint& surface, glm::dvec3& local);

}  // namespace povtrace
