#pragma once
// Follows one ray into the scene and returns the colour it brings back, as POV-Ray 3.7's Whitted
// tracer does: the nearest surface, each texture layer lit by every light that reaches it (shadow rays
// tinted by the filtering objects they pass), then the refracted and reflected rays, each traced in
// turn until max_trace_level or until its weight falls below adc_bailout; the sky sphere and the
// background for rays that escape; rainbows and fogs over the way every ray went.

#include "geometry/bounds.h"
#include "geometry/ray.h"
#include "geometry/statistics.h"
#include "render/appearance.h"
#include "render/dispersion.h"
#include "render/media.h"
#include "render/object_index.h"
#include "render/radiosity.h"
#include "render/small_vector.h"
#include "render/photon_map.h"
#include "scene/scene.h"
#include "texture/lookup_settings.h"
#include "texture/wave_sources.h"
#include "texture/surface_point.h"

#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_set>
#include <vector>

namespace povtrace {

struct LightRay;

class Tracer {
public:
    // `alphaBackground`: the picture has an alpha channel (+UA), so the background's transmit shows.
    explicit Tracer(const Scene& scene, bool alphaBackground = false);

    // The scene's gamma, noise generator and wave sources, for looking textures up.
    const LookupSettings& lookupSettings() const { return lookup_; }

    // RGB in working space and alpha (1 where a surface was hit or the background is opaque).
    glm::dvec4 trace(const Ray& ray) const;

    // The scene's radiosity (null without it), for the renderer to run its pretrace.
    Radiosity* radiosity() const { return radiosity_.get(); }

    // How many objects are drawn, how many of them lie outside the kd-tree, and the tree's shape.
    void describeIndex(std::size_t& objects, std::size_t& unbounded, KdTree::Shape& tree) const;

private:
    // Each light's colour after the shadow test at one hit, by light index: shared by the hit's layers
    // and blended textures, filled in as they ask.
    using LightCache = SmallVector<std::optional<glm::dvec3>, 8>;

    // Colour with the transmittance that the alpha channel is made from.
    struct Radiance {
        glm::dvec3 rgb{0.0};
        double transmit = 0.0;
    };

    // The interiors a ray is inside, innermost last, as POV-Ray keeps them on each ray.
    class Interiors {
    public:
        bool empty() const { return count_ == 0; }
        int size() const { return count_; }
        const Interior* innermost() const { return items_[count_ - 1]; }
        const Interior* at(int i) const { return items_[i]; }
        bool contains(const Interior* interior) const;
        void enter(const Interior* interior);
        bool leave(const Interior* interior);  // false if the ray was not inside it
    private:
        std::array<const Interior*, 16> items_{};
        int count_ = 0;
    };

    // What a ray carries besides its geometry.
    struct RayState {
        int level = 0;             // surfaces met so far on the way from the camera
        Interiors interiors;
        bool image = true;         // seen from the camera directly or through refraction only
        bool reflected = false;    // a reflection lies on its way
        bool alphaBackground = false;
        // A ray radiosity gathers along, and the radiosity depth of the surfaces it meets; it may
        // go deeper than max_trace_level (maxLevel) and stops at radiosity's adc_bailout.
        bool radiosityRay = false;
        int radiosityBounce = 0;
        int maxLevel = 0;
        double adcBailout = -1.0;
        SpectralBand band;         // set once a dispersing object has split the light
        // The lit surface collects photons: clear targets that refract them towards it cast full
        // shadows, the photons bringing the light instead.
        bool photonShadows = false;
    };

    struct Hit {
        const SceneObject* primitive = nullptr;
        double distance = 0.0;
        glm::dvec3 normal{0.0};  // as the geometry gives it: out of the solid
        int element = -1;        // the triangle of a mesh
        glm::dvec3 localPoint{0.0};  // the hit in the primitive's own space, for its uv coordinates
        glm::dvec2 parameters{0.0};  // a bicubic patch's own (u, v) at the hit, for its uv coordinates
    };
    // What the textures of the hit are looked up on: the surface at the hit, with its uv coordinates.
    SurfacePoint surfaceAt(const Ray& ray, const Hit& hit, const glm::dvec3& normal) const;
    // The textures drawn where the ray hit and how much each counts: the interior texture seen from
    // inside, a mesh face's own texture or its three textures weighted by the corners' nearness
    // (POV-Ray's Determine_Textures), or the object's.
    struct WeightedTextures {
        std::array<float, 3> weights{1.0f, 0.0f, 0.0f};
        std::array<const Texture*, 3> textures{};
        int count = 1;
    };
    WeightedTextures texturesAt(const Hit& hit, const glm::dvec3& point, bool fromInside) const;

    // `kind` says what made the ray, for the statistics; a transmitted ray (carrying on through a
    // surface that does not bend it) does not count as a new trace level.
    // `depth`, where given, is set to the distance to the surface met (infinite for none).
    Radiance traceRay(const Ray& ray, double weight, const RayState& state, RayKind kind, double* depth = nullptr) const;
    // The adc_bailout the ray stops at: radiosity's for its own rays, else the scene's.
    double adcBailoutOf(const RayState& state) const {
        return state.adcBailout >= 0.0 ? state.adcBailout : scene_.globals.adcBailout;
    }
    // Radiosity's rays pass media by unless its `media on` says otherwise.
    bool seesMedia(const RayState& state) const;
    // The light radiosity gathers at a surface (render/radiosity.h), its rays traced from `state`.
    glm::dvec3 radiosityAmbient(const glm::dvec3& point, const glm::dvec3& rawNormal, const glm::dvec3& normal,
                                double weight, const RayState& state) const;
    bool nearestHit(const Ray& ray, const RayState& state, Hit& hit) const;
    // The colour of a ray that hits nothing: the sky sphere in front of the background.
    Radiance background(const Ray& ray, const RayState& state) const;
    // What the rainbows and fogs do to the colour a ray brought back from `depth` along it.
    Radiance throughAtmosphere(const Ray& ray, double depth, const Radiance& seen, const RayState& state) const;
    // The media of the interiors, outermost first, each interior's in the order written.
    std::vector<const Media*> mediaOf(const Interiors& interiors) const;
    // What `media` do over the first `depth` of the ray; a ray that starts inside `interiors` looks
    // for the lights that its media scatter from there.
    MediaEffect mediaEffect(const std::vector<const Media*>& media, const Ray& ray, double depth, bool shadowRay,
                            const Interiors& interiors) const;
    Radiance throughMedia(const std::vector<const Media*>& media, const Ray& ray, double depth, const Radiance& seen,
                          const Interiors& interiors) const;
    // Whether every interior the ray is in is hollow: only then does the atmosphere fill its way
    // (POV-Ray's hollow rays).
    bool inHollow(const Interiors& interiors) const;
    // The interiors of the objects around `point`, where a ray from the camera starts (POV-Ray's
    // InitRayContainerState): refraction and the atmosphere start from them.
    Interiors containing(const glm::dvec3& point) const;

    // The lit colour of the surface a ray hit.
    Radiance surfaceColor(const Ray& ray, const Hit& hit, double weight, const RayState& state) const;
    // `point` is where the texture is looked up (in its pattern's space inside texture maps, <u, v, 0>
    // for uv-mapped objects); `surface` is where the ray met the surface, in world space.
    // The texture maps a texture was picked from, innermost first: a layer's normal is bent in
    // their space (POV-Ray's list of warps).
    struct EnclosingMaps {
        const Pattern* pattern = nullptr;
        const EnclosingMaps* outer = nullptr;
    };
    Radiance textureColor(const Texture& texture, const glm::dvec3& point, const SurfacePoint& surface,
                          const glm::dvec3& rawNormal, const Ray& ray, const Hit& hit, double weight,
                          const RayState& state, LightCache& lightCache,
                          const EnclosingMaps* maps = nullptr) const;
    Radiance litLayers(const Texture& texture, const glm::dvec3& point, const SurfacePoint& surface,
                       const glm::dvec3& rawNormal, const Ray& ray, const Hit& hit, double weight,
                       const RayState& state, LightCache& lightCache,
                       const EnclosingMaps* maps) const;
    glm::dvec3 bentInMaps(const Normal& normal, const glm::dvec3& point, const SurfacePoint& surface,
                          const glm::dvec3& rawNormal, const EnclosingMaps* maps) const;
    glm::dvec3 lightContribution(std::size_t lightIndex, const Finish& finish, const glm::dvec3& point,
                                 const Ray& eye, const glm::dvec3& normal, const glm::dvec3& pigment,
                                 double layerOpacity, const Appearance& appearance, const RayState& state,
                                 LightCache& lightCache) const;
    Radiance reflect(const Finish& finish, const glm::dvec3& point, const Ray& ray, const glm::dvec3& normal,
                     const glm::dvec3& rawNormal, double weight, const RayState& state) const;
    // The refracted (or, at total internal reflection, reflected) light; `totalReflection` says which.
    Radiance refract(const Finish& finish, const Interior* interior, const glm::dvec3& point, const Ray& ray,
                     const glm::dvec3& normal, const glm::dvec3& rawNormal, double weight, const RayState& state,
                     bool& totalReflection) const;
    double relativeIor(const RayState& state, const Interior* interior) const;

    // The light's colour where it reaches `point`, after the objects on the way have filtered it.
    glm::dvec3 lightThroughShadows(const LightSource& light, const LightRay& toLight, const glm::dvec3& point,
                                   const glm::dvec3& color, const RayState& state) const;
    glm::dvec3 pointShadow(const LightSource& light, double distance, Ray ray, glm::dvec3 color,
                           Interiors interiors, bool photonShadows = false) const;
    glm::dvec3 areaShadow(const LightSource& light, const glm::dvec3& point, const glm::dvec3& color,
                          const RayState& state) const;
    // How much light the surface at the hit lets through (per channel) and the interiors after it.
    // `surface` is the hit as slope and aoi see it (world space, the normal facing the shadow ray).
    glm::dvec3 shadowFilter(const Texture& texture, const glm::dvec3& point, const SurfacePoint& surface,
                            const Hit& hit, const Interiors& interiors) const;

    const Scene& scene_;
    Appearances appearances_;
    bool alphaBackground_;
    // The objects drawn, each with its bounding box: a ray that misses the box skips the object.
    struct Drawn {
        const SceneObject* object;
        BoundingBox box;        // with a margin for rounding: a ray that misses it misses the object
        BoundingBox povrayBox;  // as POV-Ray bounds the object, for ties (render/hit_order.h)
    };
    std::vector<Drawn> drawn_;
    // Photon mapping (photon_tracing.cpp): the photons shot before tracing, the light they bring
    // to a surface, and the shadows of the objects that send them.
    struct PhotonPath;
    void shootPhotons();
    void shootPhotonsAt(const LightSource& light, const Drawn& target, PhotonPath& path);
    void tracePhoton(const Ray& ray, const glm::dvec3& color, double weight, const RayState& state, PhotonPath& path) const;
    void photonSurface(const Ray& ray, const Hit& hit, glm::dvec3 color, double weight, const RayState& state,
                       PhotonPath& path) const;
    glm::dvec3 photonLight(const Finish& finish, const glm::dvec3& point, const Ray& eye, const glm::dvec3& normal,
                           const glm::dvec3& rawNormal, const glm::dvec3& pigment, double layerOpacity,
                           const Appearance& appearance, std::optional<GatheredPhotons>& gathered) const;
    bool castsPhotonShadow(const LightSource& light, const SceneObject* primitive) const;

    struct NearestHit;
    std::unique_ptr<ObjectIndex> index_;  // over drawn_
    std::unique_ptr<Radiosity> radiosity_;
    std::uint64_t id_ = 0;                // tells this tracer's per-thread caches from another's
    LookupSettings lookup_;  // the scene's gamma, for looking images up
    std::vector<const Media*> atmosphere_;  // the scene's media, those outside any object
    std::unique_ptr<const WaveSources> waves_;  // lookup_.waves, where the scene asks for other than ten
    std::unordered_set<const Interior*> solidInteriors_;  // those of objects not declared hollow
    Interiors cameraInteriors_;  // containing(camera location), shared by the rays of a perspective camera
    // Where camera rays start (a point, or an orthographic camera's rectangle with a margin) and the
    // drawn objects whose boxes reach there: the only ones containing() needs to test for them.
    BoundingBox cameraOrigins_;
    std::vector<const Drawn*> aroundCamera_;
    PhotonMap photons_;
};

}  // namespace povtrace
