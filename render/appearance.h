#pragma once
// What each primitive of the scene looks like once CSG has handed down what its children do not say
// themselves: POV-Ray gives a child without a texture its parent's, shares the parent's interior, and
// applies no_shadow and the like to the whole tree. Textures are carried into world space here, so
// that the tracer looks every one up at the world-space hit point.

#include "scene/scene.h"

#include <deque>
#include <vector>
#include <unordered_map>

namespace povtrace {

struct Appearance {
    const Texture* texture = nullptr;          // in world space
    const Texture* interiorTexture = nullptr;  // for the inside of the surface, if given
    const Interior* interior = nullptr;        // never null: each top-level object has one
    // A mesh's own textures (its texture_list), in world space, for triangles that name one.
    std::vector<const Texture*> meshTextures;
    bool noShadow = false;
    bool noImage = false;
    bool noReflection = false;
    bool doubleIlluminate = false;
    const SceneObject* topLevel = nullptr;      // the scene object the primitive belongs to
    const ObjectPhotons* photons = nullptr;     // never null: the nearest photons { } up the tree
};

class Appearances {
public:
    explicit Appearances(const Scene& scene);
    Appearances(const Appearances&) = delete;
    Appearances& operator=(const Appearances&) = delete;

    // The appearance of a primitive that a ray hit (a scene object, or a child inside one's CSG).
    const Appearance& of(const SceneObject* primitive) const { return byPrimitive_.at(primitive); }

private:
    void add(const SceneObject& object, const Transform& parentToWorld, Appearance inherited);
    const Texture* worldTexture(const Texture& texture, const Transform& parentToWorld);

    std::unordered_map<const SceneObject*, Appearance> byPrimitive_;
    std::deque<Texture> textures_;     // world-space copies of textures written inside CSG
    std::deque<Interior> interiors_;   // the default interiors of objects that give none
};

}  // namespace povtrace
