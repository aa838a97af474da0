#include "render/appearance.h"

#include "scene/texture_transform.h"

namespace povtrace {

Appearances::Appearances(const Scene& scene) {
    for (const SceneObject& object : scene.objects) {
        Appearance top;
        // A top-level object's texture is already in world space, and one it does not give is
        // #default's, which the parser has put there.
        top.texture = &*object.texture;
        top.interior = object.interior ? &*object.interior : &interiors_.emplace_back();
        top.topLevel = &object;
        top.photons = &object.photons;
        add(object, Transform{}, top);
    }
}

const Texture* Appearances::worldTexture(const Texture& texture, const Transform& parentToWorld) {
    if (parentToWorld.isIdentity()) return &texture;
    Texture& copy = textures_.emplace_back(texture);
    transformTexture(copy, parentToWorld);
    return &copy;
}

void Appearances::add(const SceneObject& object, const Transform& parentToWorld, Appearance inherited) {
    // What the object gives itself was written in its parent's space; a uv-mapped object's textures
    // follow its surface's coordinates instead, wherever it is moved.
    const Transform ownToWorld = object.uvMapping ? Transform{} : parentToWorld;
    if (object.hasTexture) inherited.texture = worldTexture(*object.texture, ownToWorld);
    if (object.interiorTexture) inherited.interiorTexture = worldTexture(*object.interiorTexture, ownToWorld);
    if (object.interior) inherited.interior = &*object.interior;
    inherited.noShadow = inherited.noShadow || object.noShadow;
    inherited.noImage = inherited.noImage || object.noImage;
    inherited.noReflection = inherited.noReflection || object.noReflection;
    inherited.doubleIlluminate = inherited.doubleIlluminate || object.doubleIlluminate;
    if (object.photons.given) inherited.photons = &object.photons;
    if (const auto* mesh = std::get_if<Mesh>(&object.shape)) {
        // Written inside the mesh: they move with the mesh's own transformation.
        const Transform toWorld = object.uvMapping ? Transform{} : object.transform.then(parentToWorld);
        inherited.meshTextures.clear();
        for (const Texture& texture : mesh->data->textures) inherited.meshTextures.push_back(worldTexture(texture, toWorld));
    }
    byPrimitive_[&object] = inherited;
    if (const auto* csg = std::get_if<Csg>(&object.shape)) {
        const Transform toWorld = object.transform.then(parentToWorld);
        for (const SceneObject& child : csg->children) add(child, toWorld, inherited);
    }
}

}  // namespace povtrace
