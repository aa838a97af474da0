#include "render/tracer.h"

#include "geometry/corner_weights.h"
#include "geometry/intersect.h"
#include "geometry/per_thread.h"
#include "geometry/statistics.h"
#include "render/area_light_jitter.h"
#include "render/atmosphere.h"
#include "render/camera_rays.h"
#include "render/fake_caustics.h"
#include "render/finish_terms.h"
#include "render/gamma.h"
#include "render/hit_order.h"
#include "render/iridescence.h"
#include "render/light_ray.h"
#include "render/projected_light.h"
#include "render/texture_blend.h"
#include "texture/blend_search.h"
#include "texture/image_lookup.h"
#include "texture/normal_perturbation.h"
#include "texture/pattern_value.h"
#include "texture/pigment_color.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>

namespace povtrace {

namespace {
// POV-Ray's tolerances. Hits closer than kMinHitDistance to a ray's origin are the surface the ray
// left (MIN_ISECT_DEPTH); shadow rays ignore hits within kShadowTolerance of either end.
constexpr double kMinHitDistance = 1e-4;
constexpr double kShadowTolerance = 1e-3;
constexpr double kEpsilon = 1e-10;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool isBlack(const glm::dvec3& c) {
    return std::fabs(c.r) < kEpsilon && std::fabs(c.g) < kEpsilon && std::fabs(c.b) < kEpsilon;
}

double brightest(const glm::dvec3& c) { return std::max({c.r, c.g, c.b}); }

// std::nextafter(d, infinity) for the distances a ray search keeps (never negative, maybe infinite),
// without the library call every object test would make.
double nextUp(double d) {
    if (!(d < kInfinity)) return d;
    if (d == 0.0) return std::numeric_limits<double>::denorm_min();
    return std::bit_cast<double>(std::bit_cast<std::uint64_t>(d) + 1);
}

}  // namespace

bool Tracer::Interiors::contains(const Interior* interior) const {
    return std::find(items_.data(), items_.data() + count_, interior) != items_.data() + count_;
}

void Tracer::Interiors::enter(const Interior* interior) {
    if (count_ < int(items_.size())) items_[count_++] = interior;
}

bool Tracer::Interiors::leave(const Interior* interior) {
    const Interior** end = items_.data() + count_;
    const Interior** found = std::find(items_.data(), end, interior);
    if (found == end) return false;
    std::copy(found + 1, end, found);
    --count_;
    return true;
}

Tracer::Tracer(const Scene& scene, bool alphaBackground)
    : scene_(scene), appearances_(scene), alphaBackground_(alphaBackground) {
    for (const Media& media : scene.atmosphere) atmosphere_.push_back(&media);
    // What the renderer draws so far: every object the geometry module intersects through and
    // through. The parser reports the rest as not rendered.
    for (const SceneObject& object : scene.objects) {
        if (!renderable(object)) continue;
        const BoundingBox box = bounds(object);
        // POV-Ray's boxes are kept in single precision: a margin covers their rounding.
        const glm::dvec3 margin = 1e-5 * (glm::abs(box.minimum) + glm::abs(box.maximum)) + 1e-9;
        drawn_.push_back({&object, {box.minimum - margin, box.maximum + margin}, box});
    }
    // POV-Ray gives each object's interior the object's hollow flag; a CSG's children without an
    // interior of their own share their parent's.
    const auto noteSolid = [&](const auto& self, const SceneObject& object, bool ownsInterior) -> void {
        if (ownsInterior && !object.hollow) solidInteriors_.insert(appearances_.of(&object).interior);
        if (const auto* csg = std::get_if<Csg>(&object.shape))
            for (const SceneObject& child : csg->children) self(self, child, child.interior.has_value());
    };
    for (const SceneObject& object : scene.objects) noteSolid(noteSolid, object, true);
    // Two surfaces at the same distance: the first in this order is seen (see NearestHit). Unbounded
    // objects come first, so that a plane wins over a box standing on it, as in POV-Ray's pictures
    // (measured on scenes/refraction_glass.pov); the others keep the scene's order.
    std::stable_partition(drawn_.begin(), drawn_.end(), [](const Drawn& d) { return isUnbounded(d.box); });
    const Camera& camera = scene.camera;
    cameraOrigins_ = CameraRays(camera).origins();
    for (const Drawn& drawn : drawn_) {
        if (glm::all(glm::lessThanEqual(drawn.box.minimum, cameraOrigins_.maximum)) &&
            glm::all(glm::lessThanEqual(cameraOrigins_.minimum, drawn.box.maximum)))
            aroundCamera_.push_back(&drawn);
    }
    cameraInteriors_ = containing(camera.location);
    std::vector<BoundingBox> boxes;
    boxes.reserve(drawn_.size());
    for (const Drawn& drawn : drawn_) boxes.push_back(drawn.box);
    index_ = std::make_unique<ObjectIndex>(boxes);
    static std::atomic<std::uint64_t> tracers{0};
    id_ = ++tracers;
    if (scene.globals.radiosity)
        radiosity_ = std::make_unique<Radiosity>(*scene.globals.radiosity, camera.location, scene.globals.maxTraceLevel);
    const GammaPolicy gamma = gammaPolicy(scene);
    lookup_.gammaHandling = gamma.enabled;
    lookup_.workingGamma = gamma.workingGamma;
    lookup_.imagesInWorkingGamma = gamma.imagesInWorkingGamma;
    lookup_.noiseGenerator = scene.globals.noiseGenerator.value_or(scene.languageVersion < 3.5 ? 1 : 2);
    if (scene.globals.numberOfWaves != kDefaultWaveCount) {
        waves_ = std::make_unique<const WaveSources>(makeWaveSources(scene.globals.numberOfWaves));
        lookup_.waves = waves_.get();
    }
    if (scene.globals.photons) shootPhotons();
}

Tracer::WeightedTextures Tracer::texturesAt(const Hit& hit, const glm::dvec3& point, bool fromInside) const {
    const Appearance& appearance = appearances_.of(hit.primitive);
    WeightedTextures found;
    found.textures[0] = appearance.texture;
    if (fromInside && appearance.interiorTexture) {
        found.textures[0] = appearance.interiorTexture;
    } else if (hit.element >= 0 && !appearance.meshTextures.empty()) {
        const MeshData& mesh = *std::get<Mesh>(hit.primitive->shape).data;
        const MeshTriangle& triangle = mesh.triangles[std::size_t(hit.element)];
        if (triangle.interpolatesTextures()) {
            const glm::dvec3 local = hit.primitive->transform.inversePoint(point);
            const auto& v = triangle.vertices;
            found.weights = cornerWeights(local, mesh.vertices[v[0]], mesh.vertices[v[1]], mesh.vertices[v[2]]);
            found.count = 3;
            for (int corner = 0; corner < 3; ++corner)
                found.textures[corner] = appearance.meshTextures[std::size_t(triangle.textures[corner])];
        } else if (triangle.textures[0] >= 0) {
            found.textures[0] = appearance.meshTextures[std::size_t(triangle.textures[0])];
        }
    }
    return found;
}

void Tracer::describeIndex(std::size_t& objects, std::size_t& unbounded, KdTree::Shape& tree) const {
    objects = drawn_.size();
    unbounded = index_->unboundedCount();
    tree = index_->tree() ? index_->tree()->shape() : KdTree::Shape{};
}

namespace {

// Whether the ray passes through the box within (0, maxDistance): slabs, as for a box shape, with
// the ray's reciprocal direction worked out once for all the boxes it is tested against. Along an axis
// the ray does not move in, the reciprocal is infinite: a slab the origin lies outside gives both
// distances the same infinity and empties the interval, one it lies inside gives (-inf, inf), and on
// the slab's face the NaN distance leaves the interval as it was (min and max keep their first
// argument), so no axis needs a case of its own. The far end starts finite so that an infinite near
// end (a slab missed while running parallel to it) still empties the interval.
bool slabsHit(const BoundingBox& box, const Ray& ray, const glm::dvec3& inverseDirection, double maxDistance) {
    if (box.maximum.x >= kUnboundedExtent || box.minimum.x <= -kUnboundedExtent) return true;
    double tNear = 0, tFar = std::min(maxDistance, std::numeric_limits<double>::max());
    for (int axis = 0; axis < 3; ++axis) {
        const double o = ray.origin[axis], inverse = inverseDirection[axis];
        const double t1 = (box.minimum[axis] - o) * inverse, t2 = (box.maximum[axis] - o) * inverse;
        tNear = std::max(tNear, std::min(t1, t2));
        tFar = std::min(tFar, std::max(t2, t1));
        if (tNear > tFar) return false;
    }
    return true;
}

bool mayHit(const BoundingBox& box, const Ray& ray, const glm::dvec3& inverseDirection, double maxDistance) {
    const bool hit = slabsHit(box, ray, inverseDirection, maxDistance);
    threadStatistics().countTest(Extra::BoundingBox, hit);
    return hit;
}

}  // namespace

glm::dvec4 Tracer::trace(const Ray& ray) const {
    RayState state;
    state.alphaBackground = alphaBackground_;
    state.interiors = ray.origin == scene_.camera.location ? cameraInteriors_ : containing(ray.origin);
    const Radiance r = traceRay(ray, 1.0, state, RayKind::Camera);
    return {r.rgb, 1.0 - r.transmit};
}

Tracer::Radiance Tracer::traceRay(const Ray& ray, double weight, const RayState& state, RayKind kind,
                                  double* depth) const {
    if (depth) *depth = kInfinity;
    if (state.level >= std::max(scene_.globals.maxTraceLevel, state.maxLevel) ||
        weight < adcBailoutOf(state))
        return {};
    threadStatistics().countRay(kind);
    Hit hit;
    const bool found = nearestHit(ray, state, hit);
    if (depth && found) *depth = hit.distance;
    RayState here = state;
    // A ray that only carries on through a surface (no bending) does not count as a new level.
    if (kind != RayKind::Transmitted) ++here.level;
    Radiance seen = found ? surfaceColor(ray, hit, weight, here) : background(ray, here);
    // The media of the objects the ray is inside, over its way to the surface (POV-Ray's
    // ComputeTextureColour): only where every one of them is hollow.
    if (found && !state.interiors.empty() && seesMedia(state) && inHollow(state.interiors)) {
        if (const std::vector<const Media*> media = mediaOf(state.interiors); !media.empty())
            seen = throughMedia(media, ray, hit.distance, seen, state.interiors);
    }
    return throughAtmosphere(ray, found ? hit.distance : kNoHitDepth, seen, state);
}

// The nearest hit among the objects the index offers. Of two hits at the same distance the object
// POV-Ray's bounding-box queue takes first wins (render/hit_order.h), and of those the one earlier
// in drawn_, whichever the index offers first.
struct Tracer::NearestHit {
    const Tracer& tracer;
    const Ray& ray;
    double minDistance;
    Hit hit;
    std::int64_t item = -1;
    glm::dvec3 inverseDirection = 1.0 / ray.direction;

    // Tests the drawn object `index` against the ray up to maxDistance, and keeps its hit if nearer.
    template <typename Skip>
    void test(std::uint32_t index, double& maxDistance, Skip&& skip) {
        const Drawn& drawn = tracer.drawn_[index];
        const double limit = item >= 0 ? nextUp(maxDistance) : maxDistance;
        // The box first: it lies in drawn_, and most candidates miss it; the object's own flags are
        // read only for those that may be hit.
        if (!mayHit(drawn.box, ray, inverseDirection, limit) || skip(*drawn.object)) return;
        if (auto found = povtrace::nearestHit(*drawn.object, ray, minDistance, limit)) {
            if (item >= 0 && found->distance == maxDistance && !winsTie(index)) return;
            maxDistance = found->distance;
            hit = {found->object, found->distance, found->normal, found->element, found->localPoint, found->parameters};
            item = index;
        }
    }

    // Whether drawn object `index` is seen rather than the current one where both lie at the same distance.
    bool winsTie(std::uint32_t index) const {
        const double mine = queueDistance(tracer.drawn_[index].povrayBox, ray);
        const double theirs = queueDistance(tracer.drawn_[std::size_t(item)].povrayBox, ray);
        return mine < theirs || (mine == theirs && index < item);
    }
};

bool Tracer::nearestHit(const Ray& ray, const RayState& state, Hit& hit) const {
    double nearest = kInfinity;
    NearestHit search{*this, ray, kMinHitDistance, {}, -1};
    const auto hidden = [&](const SceneObject& object) {
        return (state.image && object.noImage) || (state.reflected && object.noReflection) ||
               (state.radiosityRay && object.noRadiosity);
    };
    index_->forEachCandidate(ray, nearest, [&](std::uint32_t item, double& maxDistance) {
        search.test(item, maxDistance, hidden);
        return true;
    });
    hit = search.hit;
    return hit.primitive != nullptr;
}

Tracer::Radiance Tracer::background(const Ray& ray, const RayState& state) const {
    const Color sky = skyColor(scene_.skySphere, ray.direction, scene_.background, state.alphaBackground,
                               scene_.languageVersion, lookup_);
    return {sky.rgb, sky.transmit};
}

Tracer::Interiors Tracer::containing(const glm::dvec3& point) const {
    Interiors interiors;
    const auto within = [&point](const BoundingBox& box) {
        return glm::all(glm::lessThanEqual(box.minimum, point)) && glm::all(glm::lessThanEqual(point, box.maximum));
    };
    const auto test = [&](const Drawn& drawn) {
        if (within(drawn.box) && inside(*drawn.object, point)) interiors.enter(appearances_.of(drawn.object).interior);
    };
    if (within(cameraOrigins_)) {
        for (const Drawn* drawn : aroundCamera_) test(*drawn);
    } else {
        for (const Drawn& drawn : drawn_) test(drawn);
    }
    return interiors;
}

bool Tracer::inHollow(const Interiors& interiors) const {
    if (solidInteriors_.empty()) return true;
    for (int i = 0; i < interiors.size(); ++i)
        if (solidInteriors_.contains(interiors.at(i))) return false;
    return true;
}

namespace {

// A number in [0, 1) that depends only on the ray, for a rainbow's jitter: POV-Ray draws from a
// sequence shared by the rays of a thread, which no thread count here could repeat; this keeps the
// picture the same whatever the number of threads.
double rayRandom(const Ray& ray) {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int axis = 0; axis < 3; ++axis) {
        h ^= std::bit_cast<std::uint64_t>(ray.direction[axis]) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
        h *= 0xBF58476D1CE4E5B9ull;
        h ^= h >> 31;
    }
    return double(h >> 11) * 0x1.0p-53;
}

}  // namespace

// POV-Ray's TraceRay after the colour is found: rainbows (not for shadow rays), then the fogs, over
// every ray whose way is not inside a solid object.
Tracer::Radiance Tracer::throughAtmosphere(const Ray& ray, double depth, const Radiance& seen,
                                           const RayState& state) const {
    if ((scene_.rainbows.empty() && scene_.fogs.empty() && scene_.atmosphere.empty()) || !inHollow(state.interiors))
        return seen;
    Color c{seen.rgb, 0.0, seen.transmit};
    if (!scene_.rainbows.empty())
        c = applyRainbows(scene_.rainbows, ray, depth, c, lookup_, [&ray] { return rayRandom(ray); });
    if (!scene_.atmosphere.empty() && seesMedia(state)) {
        const Radiance through = throughMedia(atmosphere_, ray, depth, {c.rgb, c.transmit}, state.interiors);
        c.rgb = through.rgb;
        c.transmit = through.transmit;
    }
    if (!scene_.fogs.empty()) c = applyFogs(scene_.fogs, ray, depth, c, false, lookup_);
    return {c.rgb, c.transmit};
}

std::vector<const Media*> Tracer::mediaOf(const Interiors& interiors) const {
    std::vector<const Media*> media;
    for (int i = 0; i < interiors.size(); ++i)
        for (const Media& m : interiors.at(i)->media) media.push_back(&m);
    return media;
}

MediaEffect Tracer::mediaEffect(const std::vector<const Media*>& media, const Ray& ray, double depth, bool shadowRay,
                                const Interiors& interiors) const {
    // What a medium scatters comes from the lights as a surface there would see them: through the
    // objects (and their media) on the way, as the ray's own interiors begin it (POV-Ray's TestShadow
    // from each sample).
    const LightReaching reaching = [&](std::size_t index, const glm::dvec3& point, glm::dvec3& color,
                                       glm::dvec3& towards) {
        const LightSource& light = scene_.lights[index];
        const LightRay toLight = lightRay(light, point);
        towards = toLight.direction;
        color = light.color.rgb * lightAttenuation(light, point, toLight);
        if (isBlack(color)) return false;
        RayState state;
        state.interiors = interiors;
        color = lightThroughShadows(light, toLight, point, color, state);
        if (light.mediaAttenuation && light.mediaInteraction && !scene_.fogs.empty() && inHollow(interiors))
            color = applyFogs(scene_.fogs, {point, toLight.direction}, toLight.distance, Color{color}, true, lookup_).rgb;
        return !isBlack(color);
    };
    // Numbers for method 1 and jitter that depend only on the ray, as rayRandom's do.
    std::uint64_t seed = std::bit_cast<std::uint64_t>(rayRandom(ray)) ^ std::bit_cast<std::uint64_t>(depth);
    const std::function<double()> random = [&seed] {
        seed += 0x9E3779B97F4A7C15ull;
        std::uint64_t z = seed;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    return integrateMedia(media, {ray, depth, shadowRay}, scene_.lights, reaching, lookup_, random);
}

Tracer::Radiance Tracer::throughMedia(const std::vector<const Media*>& media, const Ray& ray, double depth,
                                      const Radiance& seen, const Interiors& interiors) const {
    const MediaEffect effect = mediaEffect(media, ray, depth, false, interiors);
    return {effect.apply(seen.rgb), seen.transmit * greyscale(effect.transmittance)};
}

SurfacePoint Tracer::surfaceAt(const Ray& ray, const Hit& hit, const glm::dvec3& normal) const {
    SurfacePoint surface{ray.at(hit.distance), normal, ray.direction};
    surface.primitive = hit.primitive;
    surface.element = hit.element;
    surface.localPoint = hit.localPoint;
    surface.parameters = hit.parameters;
    return surface;
}

Tracer::Radiance Tracer::surfaceColor(const Ray& ray, const Hit& hit, double weight, const RayState& state) const {
    glm::dvec3 rawNormal = hit.normal;
    const bool fromInside = glm::dot(rawNormal, ray.direction) > 0.0;
    if (fromInside) rawNormal = -rawNormal;
    const SurfacePoint surface = surfaceAt(ray, hit, rawNormal);
    // uv_mapping: the object's textures are looked up at <u, v, 0> instead of the point.
    const glm::dvec3 texturePoint = hit.primitive->uvMapping ? uvPoint(surface) : surface.point;
    // Each light's colour after the shadow test, shared by all layers and blended textures of the hit.
    LightCache lightCache(scene_.lights.size(), std::nullopt);
    const WeightedTextures textures = texturesAt(hit, surface.point, fromInside);
    Radiance sum;
    for (int i = 0; i < textures.count; ++i) {
        const double w = textures.weights[i];
        if (w < scene_.globals.adcBailout) continue;  // as POV-Ray, a texture that counts for next to nothing is left out
        const Radiance r =
            textureColor(*textures.textures[i], texturePoint, surface, rawNormal, ray, hit, weight, state, lightCache);
        sum.rgb += w * r.rgb;
        sum.transmit += w * r.transmit;
    }
    return sum;
}

Tracer::Radiance Tracer::textureColor(const Texture& texture, const glm::dvec3& point, const SurfacePoint& surface,
                                      const glm::dvec3& rawNormal, const Ray& ray, const Hit& hit, double weight,
                                      const RayState& state, LightCache& lightCache,
                                      const EnclosingMaps* maps) const {
    if (texture.isPlain()) return litLayers(texture, point, surface, rawNormal, ray, hit, weight, state, lightCache, maps);
    glm::dvec3 local;
    const TextureBlend blend = blendAt(texture, point, surface, local);
    const EnclosingMaps inner{&texture.pattern, maps};
    Radiance sum;
    blend.forEach([&](const Texture& blended, double w) {
        const Radiance r = textureColor(blended, local, surface, rawNormal, ray, hit, weight, state, lightCache, &inner);
        sum.rgb += w * r.rgb;
        sum.transmit += w * r.transmit;
    });
    return sum;
}

// The layer's normal bent in the space of the texture maps it was picked from: carried into each,
// outermost first, and back out, innermost first.
glm::dvec3 Tracer::bentInMaps(const Normal& normal, const glm::dvec3& point, const SurfacePoint& surface,
                              const glm::dvec3& rawNormal, const EnclosingMaps* maps) const {
    std::array<const Pattern*, 16> chain{};
    std::size_t depth = 0;
    for (const EnclosingMaps* m = maps; m && depth < chain.size(); m = m->outer) chain[depth++] = m->pattern;
    glm::dvec3 n = rawNormal;
    for (std::size_t i = depth; i-- > 0;) n = intoPatternSpace(*chain[i], n);
    n = perturbedNormal(normal, point, n, lookup_, &surface);
    for (std::size_t i = 0; i < depth; ++i) n = outOfPatternSpace(*chain[i], n);
    return n;
}

// POV-Ray's ComputeLightedTexture: each layer adds its own lit colour, seen through the layers above
// it; then the light passing through all of them (refraction), then each layer's reflection.
Tracer::Radiance Tracer::litLayers(const Texture& texture, const glm::dvec3& texturePoint, const SurfacePoint& surface,
                                   const glm::dvec3& rawNormal, const Ray& ray, const Hit& hit, double weight,
                                   const RayState& state, LightCache& lightCache,
                                   const EnclosingMaps* maps) const {
    // Light, shadows, reflection and refraction start where the ray met the surface, wherever the
    // texture was looked up.
    const glm::dvec3& point = surface.point;
    const Appearance& appearance = appearances_.of(hit.primitive);
    const double adcBailout = scene_.globals.adcBailout;
    struct LayerReflection {
        const Finish* finish;
        glm::dvec3 normal;
        Reflectivity reflectivity;
    };
    SmallVector<LayerReflection, 4> reflections;
    Radiance result;
    glm::dvec3 filter(1.0);  // what of the light from behind gets through the layers so far
    double clearness = 1.0;
    const TextureLayers layers = layersTopFirst(texture);
    glm::dvec3 topNormal = rawNormal;
    std::optional<glm::dvec3> gathered, gatheredBehind;  // radiosity's light here, and behind the surface
    std::optional<GatheredPhotons> photonsHere;  // the photons around the hit, found for the first layer
    RayState litState = state;
    litState.photonShadows = !photons_.empty() && appearance.photons->collect;
    for (const Texture* layer : layers) {
        if (clearness <= adcBailout) break;
        const Finish& finish = layer->finish;
        const glm::dvec3 normal =
            layer->normal ? bentInMaps(*layer->normal, texturePoint, surface, rawNormal, maps) : rawNormal;
        if (layer == layers.front()) topNormal = normal;
        // As in POV-Ray, slope and aoi read the unperturbed normal, whatever the layer's normal does.
        const Color pigment = pigmentColor(layer->pigment, texturePoint, lookup_, &surface);

        const double cosIncidence = -glm::dot(ray.direction, normal);
        Reflectivity reflection = reflectivity(finish.reflection, cosIncidence, relativeIor(state, appearance.interior),
                                               weight * clearness);
        if (finish.reflection.metallic != 0.0)
            reflection.color = metallicTint(finish.reflection.metallic, cosIncidence, pigment.rgb, reflection.color);
        reflections.push_back({&finish, normal, reflection});

        const double layerOpacity = opacity(pigment, scene_.languageVersion);
        glm::dvec3 own = pigment.rgb * finish.emission * layerOpacity;
        // With radiosity the light gathered takes the place of ambient (scenes before 3.7 keep both).
        if (!radiosity_ || scene_.languageVersion < 3.7)
            own += pigment.rgb * finish.ambient * scene_.globals.ambientLight * layerOpacity;
        if (radiosity_ && radiosity_->gathers(state.radiosityBounce)) {
            // Gathered once per texture and side, where it first counts for more than adc_bailout;
            // `diffuse A, B` gathers behind the surface too, for B.
            const double bailout = adcBailoutOf(state);
            const auto addGathered = [&](std::optional<glm::dvec3>& light, double amount, double side) {
                if (!light) {
                    const double most = greyscale(filter * pigment.rgb) * layerOpacity * amount;
                    if (most > bailout)
                        light = radiosityAmbient(point, side * rawNormal, side * normal, weight * most, state);
                }
                if (light) own += pigment.rgb * *light * (layerOpacity * amount);
            };
            addGathered(gathered, finish.diffuse, 1.0);
            if (finish.backsideDiffuse != 0.0) addGathered(gatheredBehind, finish.backsideDiffuse, -1.0);
        }
        // The pretrace's own rays only carry radiosity's rays to the surfaces: POV-Ray leaves their
        // lights out, which do not change the samples.
        const bool lit = !radiosity_ || !radiosity_->pretracing() || state.radiosityRay;
        if (lit && (finish.diffuse != 0.0 || finish.backsideDiffuse != 0.0 || finish.specular != 0.0 || finish.phong != 0.0)) {
            for (std::size_t i = 0; i < scene_.lights.size(); ++i)
                own += lightContribution(i, finish, point, ray, normal, pigment.rgb, layerOpacity, appearance, litState,
                                         lightCache);
            own += photonLight(finish, point, ray, normal, rawNormal, pigment.rgb, layerOpacity, appearance, photonsHere);
        }
        result.rgb += own * filter;

        filter *= transmittance(pigment);
        if (finish.conserveEnergy) filter *= glm::min(glm::dvec3(1.0), glm::dvec3(1.0) - reflection.color);
        clearness = std::min(1.0, std::fabs(greyscale(filter)));
    }

    bool totalReflection = false;
    if (clearness > adcBailout) {
        const Interior* interior = appearance.interior;
        const double throughWeight = weight * brightest(glm::abs(filter));
        const Radiance through = refract(layers.front()->finish, interior, point, ray, topNormal, rawNormal,
                                         throughWeight, state, totalReflection);
        glm::dvec3 fade(1.0);
        if (state.interiors.contains(interior)) fade = interiorFade(*interior, hit.distance, false);
        if (totalReflection) {
            result.rgb += fade * through.rgb;
        } else {
            result.rgb += fade * through.rgb * filter;
            result.transmit = greyscale(fade) * through.transmit * clearness;
        }
    }

    for (const LayerReflection& layer : reflections) {
        if (totalReflection && glm::all(glm::lessThanEqual(glm::abs(topNormal - layer.normal), glm::dvec3(kEpsilon))))
            continue;  // the refraction already reflected along this normal
        if (layer.reflectivity.color == glm::dvec3(0.0)) continue;
        const Radiance mirrored = reflect(*layer.finish, point, ray, layer.normal, rawNormal, layer.reflectivity.weight, state);
        const double exponent = layer.finish->reflection.exponent;
        glm::dvec3 seen = mirrored.rgb;
        if (exponent != 1.0) seen = glm::pow(seen, glm::dvec3(1.0 / exponent));
        result.rgb += layer.reflectivity.color * seen;
    }
    return result;
}

bool Tracer::seesMedia(const RayState& state) const {
    return !state.radiosityRay || radiosity_->settings().media;
}

glm::dvec3 Tracer::radiosityAmbient(const glm::dvec3& point, const glm::dvec3& rawNormal, const glm::dvec3& normal,
                                    double weight, const RayState& state) const {
    return radiosity_->ambient(point, rawNormal, normal, weight, state.radiosityBounce, [&](const GatherRay& gather) {
        RayState next = state;
        next.level = gather.traceLevel;
        next.maxLevel = gather.maxTraceLevel;
        next.adcBailout = gather.adcBailout;
        next.radiosityRay = true;
        next.radiosityBounce = gather.bounce;
        next.image = false;
        next.reflected = false;
        next.alphaBackground = false;
        Gathered seen;
        seen.color = traceRay(gather.ray, gather.weight, next, RayKind::Reflected, &seen.distance).rgb;
        return seen;
    });
}

glm::dvec3 Tracer::lightContribution(std::size_t lightIndex, const Finish& finish, const glm::dvec3& point,
                                     const Ray& eye, const glm::dvec3& normal, const glm::dvec3& pigment,
                                     double layerOpacity, const Appearance& appearance, const RayState& state,
                                     LightCache& lightCache) const {
    const LightSource& light = scene_.lights[lightIndex];
    const LightRay toLight = lightRay(light, point);
    glm::dvec3 color = light.color.rgb * lightAttenuation(light, point, toLight);
    if (isBlack(color)) return glm::dvec3(0.0);  // outside a spotlight's cone
    bool backside = false;
    if (!appearance.doubleIlluminate && glm::dot(normal, toLight.direction) < kEpsilon) {
        if (finish.backsideDiffuse == 0.0) return glm::dvec3(0.0);
        backside = true;
    }
    if (!light.shadowless || light.projectedThrough) {
        std::optional<glm::dvec3>& cached = lightCache[lightIndex];
        if (!cached) {
            cached = lightThroughShadows(light, toLight, point, color, state);
            // A light with media_attenuation is dimmed by the fogs on its way (POV-Ray's
            // ComputeShadowMedia). POV-Ray does so piece by piece between the objects the shadow ray
            // passes, leaving out pieces inside solid ones; here over the whole way.
            if (light.mediaAttenuation && light.mediaInteraction && !scene_.fogs.empty() && inHollow(state.interiors))
                cached = applyFogs(scene_.fogs, {point, toLight.direction}, toLight.distance, Color{*cached}, true, lookup_).rgb;
        }
        color = *cached;
    }
    if (isBlack(color)) return glm::dvec3(0.0);
    const double cosIncidence = glm::dot(normal, toLight.direction);
    glm::dvec3 sum = diffuseTerm(finish, cosIncidence, backside, layerOpacity) * pigment * color;
    // Shadowless (fill) lights make no highlights, and neither does light from behind; nor do the
    // surfaces radiosity gathers from (highlights would make its samples splotchy).
    if (!light.shadowless && !backside && !state.radiosityRay) {
        auto highlight = [&](double intensity) {
            return finish.metallic > 0.0 ? intensity * metallicTint(finish.metallic, cosIncidence, pigment, color)
                                         : intensity * color;
        };
        if (finish.phong > 0.0) sum += highlight(phongTerm(finish, eye.direction, normal, toLight.direction));
        if (finish.specular > 0.0) sum += highlight(specularTerm(finish, eye.direction, normal, toLight.direction));
    }
    // The film tints the diffuse light and the highlights alike.
    if (finish.iridescence && finish.iridescence->amount > 0.0) {
        const Iridescence& irid = *finish.iridescence;
        sum *= iridFactor(irid, iridFilmThickness(irid, point, lookup_.noiseGenerator), scene_.globals.iridWavelength,
                          toLight.direction, eye.direction, normal);
    }
    return sum;
}

// The ratio of indices of refraction that fresnel reflection sees (POV-Ray's ComputeRelativeIOR,
// whose choice of the medium on the other side is simpler than refraction's).
double Tracer::relativeIor(const RayState& state, const Interior* interior) const {
    const Interiors& inside = state.interiors;
    if (inside.empty()) return interior->ior;
    if (inside.contains(interior)) return inside.size() == 1 ? 1.0 / interior->ior : inside.innermost()->ior / interior->ior;
    return interior->ior / inside.innermost()->ior;
}

Tracer::Radiance Tracer::reflect(const Finish& finish, const glm::dvec3& point, const Ray& ray, const glm::dvec3& normal,
                                 const glm::dvec3& rawNormal, double weight, const RayState& state) const {
    glm::dvec3 direction = ray.direction - 2.0 * glm::dot(ray.direction, normal) * normal;
    // A bumped normal can send the ray into the surface: bend it back out, as POV-Ray does.
    const double n = glm::dot(direction, rawNormal);
    if (n < 0.0) {
        if (glm::dot(direction, normal) < 0.0) direction = ray.direction - 2.0 * glm::dot(ray.direction, rawNormal) * rawNormal;
        else direction += -2.0 * n * rawNormal;
    }
    RayState next = state;
    next.image = false;
    next.reflected = true;
    next.alphaBackground = false;
    const Ray mirrored{point, glm::normalize(direction)};
    Radiance seen = traceRay(mirrored, weight, next, RayKind::Reflected);
    // The film tints what it mirrors as it tints a light from the mirror direction.
    if (finish.iridescence && finish.iridescence->amount > 0.0) {
        const Iridescence& irid = *finish.iridescence;
        seen.rgb *= iridFactor(irid, iridFilmThickness(irid, point, lookup_.noiseGenerator),
                               scene_.globals.iridWavelength, mirrored.direction, ray.direction, normal);
    }
    return seen;
}

Tracer::Radiance Tracer::refract(const Finish& finish, const Interior* interior, const glm::dvec3& point, const Ray& ray,
                                 const glm::dvec3& normal, const glm::dvec3& rawNormal, double weight,
                                 const RayState& state, bool& totalReflection) const {
    // Which side of which interior the ray goes to. Nested objects count as outside the ones around
    // them; where objects overlap, the overlap belongs to the one entered last. The dispersions
    // pair up as the indices do.
    RayState next = state;
    double ior = 1.0;
    double dispersion = 1.0;
    int bands = interior->dispersionSamples;
    Interiors& inside = next.interiors;
    if (inside.empty()) {
        inside.enter(interior);
        ior = 1.0 / interior->ior;
        dispersion = 1.0 / interior->dispersion;
    } else if (inside.innermost() == interior) {
        inside.leave(interior);
        if (inside.empty()) {
            ior = interior->ior;
            dispersion = interior->dispersion;
        } else {
            ior = interior->ior / inside.innermost()->ior;
            dispersion = interior->dispersion / inside.innermost()->dispersion;
            bands = std::max(bands, inside.innermost()->dispersionSamples);
        }
    } else if (inside.leave(interior)) {
        ior = 1.0;
    } else {
        ior = inside.innermost()->ior / interior->ior;
        dispersion = inside.innermost()->dispersion / interior->dispersion;
        inside.enter(interior);
    }
    totalReflection = false;
    if (std::fabs(ior - 1.0) < kEpsilon && std::fabs(dispersion - 1.0) < kEpsilon)
        return traceRay({point, ray.direction}, weight, next, RayKind::Transmitted);

    double n = glm::dot(ray.direction, normal);
    glm::dvec3 facing = normal;
    if (n <= 0.0) n = -n;
    else facing = -normal;
    // Heckbert's method.
    const auto bend = [&](double ratio, const RayState& along, bool& reflected) {
        double t = 1.0 + ratio * ratio * (n * n - 1.0);
        if (t < 0.0) {
            reflected = true;
            return reflect(finish, point, ray, normal, rawNormal, weight, state);
        }
        t = ratio * n - std::sqrt(t);
        return traceRay({point, ratio * ray.direction + t * facing}, weight, along, RayKind::Refracted);
    };
    if (std::fabs(dispersion - 1.0) < kEpsilon) return bend(ior, next, totalReflection);
    if (state.band.monochromatic()) return bend(state.band.ior(ior, dispersion), next, totalReflection);
    // White light splits: each band bends by its own index and is seen in its own hue. POV-Ray
    // treats a band's total internal reflection as light let through, and the sum as opaque.
    Radiance sum;
    for (int band = 0; band < bands; ++band) {
        next.band = SpectralBand::of(band, bands);
        bool reflected = false;
        sum.rgb += bend(next.band.ior(ior, dispersion), next, reflected).rgb * next.band.hue();
    }
    sum.rgb /= double(bands);
    return sum;
}

glm::dvec3 Tracer::lightThroughShadows(const LightSource& light, const LightRay& toLight, const glm::dvec3& point,
                                       const glm::dvec3& color, const RayState& state) const {
    // Radiosity's rays see an area light as a point light at its centre (POV-Ray turns area lights
    // off in the quality its gathering traces with).
    if (light.hasAreaLight && light.area.size1 > 0 && light.area.size2 > 0 && !state.radiosityRay)
        return areaShadow(light, point, color, state);
    return pointShadow(light, toLight.distance, {point, toLight.direction}, color, state.interiors, state.photonShadows);
}

namespace {

// Per thread, the object that last blocked each light completely: POV-Ray tests it first, since the
// next shadow ray is likely blocked by it too. It only saves time: an object that blocks all light
// leaves black whatever else lies on the way.
struct BlockerCache {
    std::uint64_t tracer = 0;
    std::vector<std::int64_t> byLight;  // index into the drawn objects, -1 for none
};


}  // namespace

// POV-Ray's TracePointLightShadowRay: from the surface towards the light, every object on the way
// filters the light; an opaque one stops it.
glm::dvec3 Tracer::pointShadow(const LightSource& light, double distance, Ray ray, glm::dvec3 color, Interiors interiors,
                               bool photonShadows) const {
    // The stretch next to the light where nothing can shadow it: the tolerance, or for a projected
    // light all from the projecting object on.
    double margin = kShadowTolerance;
    if (light.projectedThrough) {
        const std::optional<double> reach = projectedShadowReach(*light.projectedThrough, ray, distance);
        if (!reach) return glm::dvec3(0.0);
        if (light.shadowless) return color;
        margin = std::max(margin, distance - *reach);
    }
    BlockerCache& blockers = perThread<BlockerCache>();
    if (blockers.tracer != id_) blockers = {id_, std::vector<std::int64_t>(scene_.lights.size(), -1)};
    std::int64_t& blocker = blockers.byLight[std::size_t(&light - scene_.lights.data())];
    auto filterAt = [&](const Hit& hit) {
        if (photonShadows && castsPhotonShadow(light, hit.primitive)) return glm::dvec3(0.0);
        const bool fromInside = glm::dot(hit.normal, ray.direction) > 0.0;
        const SurfacePoint surface = surfaceAt(ray, hit, fromInside ? -hit.normal : hit.normal);
        const glm::dvec3 texturePoint = hit.primitive->uvMapping ? uvPoint(surface) : surface.point;
        const WeightedTextures textures = texturesAt(hit, surface.point, fromInside);
        glm::dvec3 sum(0.0);
        for (int i = 0; i < textures.count; ++i)
            sum += double(textures.weights[i]) * shadowFilter(*textures.textures[i], texturePoint, surface, hit, interiors);
        return sum;
    };
    threadStatistics().countRay(RayKind::Shadow);
    if (blocker >= 0) {
        const auto found = povtrace::nearestHit(*drawn_[blocker].object, ray, kShadowTolerance, distance);
        const bool blocks = found && found->distance < distance - margin &&
                            isBlack(filterAt({found->object, found->distance, found->normal, found->element,
                                              found->localPoint, found->parameters}));
        threadStatistics().countTest(Extra::ShadowCacheHit, blocks);
        if (blocks) return glm::dvec3(0.0);
    }
    bool filtered = false;  // light passed a clear object already
    const bool attenuate = light.mediaAttenuation && light.mediaInteraction && !atmosphere_.empty();
    for (;;) {
        // The nearest object on the way, unless an opaque one turns up first: that one leaves the
        // light black whatever lies before it, and the walk can stop there.
        NearestHit search{*this, ray, kShadowTolerance, {}, -1};
        bool blocked = false;
        double nearest = distance - margin;
        const auto passes = [](const SceneObject& object) { return object.noShadow; };
        index_->forEachCandidate(ray, nearest, [&](std::uint32_t item, double& maxDistance) {
            const std::int64_t before = search.item;
            search.test(item, maxDistance, passes);
            if (search.item == before || !isBlack(filterAt(search.hit))) return true;
            blocked = true;
            return false;
        });
        if (blocked) {
            blocker = search.item;
            return glm::dvec3(0.0);
        }
        const Hit& hit = search.hit;
        if (!hit.primitive) {
            if (attenuate && distance > kShadowTolerance && inHollow(interiors))
                color = mediaEffect(atmosphere_, ray, distance, true, interiors).apply(color);
            return color;
        }
        color *= filterAt(hit);
        if (isBlack(color)) {
            if (!filtered) blocker = search.item;
            return glm::dvec3(0.0);
        }
        filtered = true;
        // The media of the objects the shadow ray is inside dim the light on its way to this surface
        // (POV-Ray's ComputeShadowColour); those of the scene, for a light with media_attenuation.
        if (!interiors.empty() && inHollow(interiors)) {
            if (const std::vector<const Media*> media = mediaOf(interiors); !media.empty())
                color = mediaEffect(media, ray, hit.distance, true, interiors).apply(color);
        }
        if (attenuate && inHollow(interiors)) color = mediaEffect(atmosphere_, ray, hit.distance, true, interiors).apply(color);
        // The ray enters the object here, or leaves it.
        const Interior* interior = appearances_.of(hit.primitive).interior;
        if (interiors.empty() || !interiors.leave(interior)) interiors.enter(interior);
        distance -= hit.distance;
        ray.origin = ray.at(hit.distance);
    }
}

glm::dvec3 Tracer::shadowFilter(const Texture& texture, const glm::dvec3& point, const SurfacePoint& surface,
                                const Hit& hit, const Interiors& interiors) const {
    if (!texture.isPlain()) {
        glm::dvec3 local;
        const TextureBlend blend = blendAt(texture, point, surface, local);
        glm::dvec3 through(0.0);
        blend.forEach([&](const Texture& blended, double w) { through += w * shadowFilter(blended, local, surface, hit, interiors); });
        return through;
    }
    const Interior* interior = appearances_.of(hit.primitive).interior;
    const double caustics = interior ? interior->caustics : 0.0;
    glm::dvec3 through(1.0);
    for (const Texture* layer : layersTopFirst(texture)) {
        through *= transmittance(pigmentColor(layer->pigment, point, lookup_, &surface));
        if (caustics != 0.0) {
            const glm::dvec3 normal =
                layer->normal ? bentInMaps(*layer->normal, point, surface, surface.normal, nullptr) : surface.normal;
            through *= fakeCausticsGain(caustics, normal, surface.rayDirection);
        }
    }
    if (interiors.contains(interior)) through *= interiorFade(*interior, hit.distance, true);
    return through;
}

// POV-Ray's TraceAreaLightShadowRay: the corners of the light's grid first, each quarter subdivided
// while the corners differ (or down to the adaptive level), averaging what reaches the point. A
// jittered light moves each sample within its cell.
glm::dvec3 Tracer::areaShadow(const LightSource& light, const glm::dvec3& point, const glm::dvec3& color,
                              const RayState& state) const {
    const AreaLight& area = light.area;
    glm::dvec3 axis1 = area.axis1, axis2 = area.axis2;
    if (area.orient) {
        const glm::dvec3 d = lightRay(light, point).direction;
        const double length = glm::length(axis1);
        const glm::dvec3 up = std::fabs(std::fabs(d.z) - 1.0) < 0.01 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
        axis1 = glm::normalize(glm::cross(d, up)) * length;
        axis2 = glm::normalize(glm::cross(d, glm::normalize(glm::cross(d, up)))) * length;
    }
    const int size1 = area.size1, size2 = area.size2;
    std::vector<std::optional<glm::dvec3>> grid(std::size_t(size1) * size2);
    auto sample = [&](int u, int v) -> glm::dvec3 {
        std::optional<glm::dvec3>& known = grid[std::size_t(u) * size2 + v];
        if (known) return *known;
        glm::dvec3 offset(0.0);
        glm::dvec2 cell(u, v);
        if (area.jitter) cell += areaLightJitter(point, std::size_t(&light - scene_.lights.data()), u, v);
        if (area.circular) {
            double ju = cell.x / (size1 - 1) - 0.5 + 0.001, jv = cell.y / (size2 - 1) - 0.5 + 0.001;
            const double scale = std::max(std::fabs(ju), std::fabs(jv)) / std::sqrt(ju * ju + jv * jv);
            offset = axis1 * (ju * scale) + axis2 * (jv * scale);
        } else {
            if (size1 > 1) offset += axis1 * (cell.x / (size1 - 1) - 0.5);
            if (size2 > 1) offset += axis2 * (cell.y / (size2 - 1) - 0.5);
        }
        const LightRay toSample = lightRay(light, point, offset);
        known = pointShadow(light, toSample.distance, {point, toSample.direction}, color, state.interiors,
                            state.photonShadows);
        return *known;
    };
    auto distance = [](const glm::dvec3& a, const glm::dvec3& b) {
        const glm::dvec3 d = glm::abs(a - b);
        return d.r + d.g + d.b;
    };
    auto subset = [&](auto& self, int u1, int v1, int u2, int v2, int level) -> glm::dvec3 {
        glm::dvec3 corner[4] = {sample(u1, v1), sample(u2, v1), sample(u1, v2), sample(u2, v2)};
        if ((u2 - u1 > 1 || v2 - v1 > 1) &&
            (level < area.adaptive || distance(corner[0], corner[1]) > 0.1 || distance(corner[1], corner[3]) > 0.1 ||
             distance(corner[3], corner[2]) > 0.1 || distance(corner[2], corner[0]) > 0.1)) {
            const int uLow = int(std::floor((u1 + u2) / 2.0)), uHigh = int(std::ceil((u1 + u2) / 2.0));
            const int vLow = int(std::floor((v1 + v2) / 2.0)), vHigh = int(std::ceil((v1 + v2) / 2.0));
            corner[0] = self(self, u1, v1, uLow, vLow, level + 1);
            corner[1] = self(self, uHigh, v1, u2, vLow, level + 1);
            corner[2] = self(self, u1, vHigh, uLow, v2, level + 1);
            corner[3] = self(self, uHigh, vHigh, u2, v2, level + 1);
        }
        return (corner[0] + corner[1] + corner[2] + corner[3]) * 0.25;
    };
    return subset(subset, 0, 0, size1 - 1, size2 - 1, 0);
}

}  // namespace povtrace
