// Photon mapping as POV-Ray 3.7 does it: before the picture is traced, each light shoots photons in
// rings across the bounding sphere of each target object; those the targets bend or mirror are kept
// where they land, and when the picture is traced the photons near a surface light it in place of
// the light the targets held back. Surface photons only: no media photons, no photons from an area
// light's grid, no photon map files.

#include "render/tracer.h"

#include "render/finish_terms.h"
#include "render/light_ray.h"
#include "render/texture_blend.h"
#include "texture/normal_perturbation.h"
#include "texture/pigment_color.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace povtrace {
namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
constexpr double kPi = std::numbers::pi;

// The jitter of the shooting grid. POV-Ray draws it from a per-thread sequence; a fixed sequence
// per light and target keeps the photons the same whatever the threads.
class ShootingJitter {
public:
    explicit ShootingJitter(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull) {}
    double next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    }

private:
    std::uint64_t state_;
};

// `v` turned by `angle` about the unit `axis`.
glm::dvec3 rotated(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

// Whether a photon reflects (or refracts) at an object: the object's or the light's own 'on', and
// neither saying 'off'.
bool photonsAllowed(std::optional<bool> object, std::optional<bool> light) {
    return (object.value_or(false) && light.value_or(true)) || (object.value_or(true) && light.value_or(false));
}

glm::dvec3 mirrored(const glm::dvec3& direction, const glm::dvec3& normal, const glm::dvec3& rawNormal) {
    glm::dvec3 out = direction - 2.0 * glm::dot(direction, normal) * normal;
    const double n = glm::dot(out, rawNormal);
    if (n < 0.0) {
        if (glm::dot(out, normal) < 0.0) out = direction - 2.0 * glm::dot(direction, rawNormal) * rawNormal;
        else out += -2.0 * n * rawNormal;
    }
    return glm::normalize(out);
}

}  // namespace

struct Tracer::PhotonPath {
    const LightSource* light = nullptr;
    const SceneObject* target = nullptr;
    double spacing = 0.0;  // between photons where they land, as given or worked out from a count
    double spread = 0.0;   // the angle (or, for a parallel light, the distance) between photons
    double depth = 0.0;   // how far the photon has come from the light
    int level = 0;
    int maxLevel = 5;
    double adcBailout = 1.0 / 255.0;
    // Objects hit before the target must let photons through (pass_through) or stop them.
    bool passPrevious = true;
    bool passThis = false;
    bool hitTarget = false;
    PhotonMap* map = nullptr;
};

void Tracer::shootPhotons() {
    PhotonSettings settings = *scene_.globals.photons;
    // Which light shoots at which target: one of them says refraction (or reflection) on, and
    // neither says off.
    struct Combo {
        const LightSource* light;
        const Drawn* target;
        bool refracts, reflects;
    };
    std::vector<Combo> combos;
    for (const LightSource& light : scene_.lights) {
        for (const Drawn& drawn : drawn_) {
            const ObjectPhotons& photons = drawn.object->photons;
            if (!photons.target || isUnbounded(drawn.povrayBox)) continue;
            const bool refracts = (photons.refraction.value_or(false) || light.photons.refraction.value_or(false)) &&
                                  photons.refraction.value_or(true) && light.photons.refraction.value_or(true);
            const bool reflects = (photons.reflection.value_or(false) || light.photons.reflection.value_or(false)) &&
                                  photons.reflection.value_or(true) && light.photons.reflection.value_or(true);
            if (refracts || reflects) combos.push_back({&light, &drawn, refracts, reflects});
        }
    }
    if (settings.spacing <= 0.0 && settings.count > 0) {
        // count N: POV-Ray's guess of how many photons a spacing of 1 gives (the targets' bounding
        // discs over the spacing squared, more for targets that split photons, half of them missing),
        // and the spacing scaled so that the guess comes to N.
        double estimate = 0.0;
        for (const Combo& combo : combos) {
            if (combo.light->shadowless) continue;
            const double radius = glm::length(combo.target->povrayBox.maximum - combo.target->povrayBox.minimum) / 2.0;
            double x = radius / combo.target->object->photons.spacingMultiplier;
            x = x * x * kPi;
            if (combo.refracts && combo.reflects) x *= 1.5;
            if (combo.target->object->photons.collect && combo.refracts) x *= combo.reflects ? 3.0 : 2.0;
            estimate += 0.5 * x;
        }
        settings.spacing = std::sqrt(estimate / double(settings.count));
    }
    if (settings.spacing <= 0.0) return;
    PhotonPath path;
    path.map = &photons_;
    path.spacing = settings.spacing;
    path.maxLevel = settings.maxTraceLevel.value_or(scene_.globals.maxTraceLevel);
    path.adcBailout = settings.adcBailout.value_or(scene_.globals.adcBailout);
    for (const Combo& combo : combos) {
        path.light = combo.light;
        path.target = combo.target->object;
        shootPhotonsAt(*combo.light, *combo.target, path);
    }
    photons_.build(settings);
}

// POV-Ray's ShootPhotonsAtObject: rings of photons around the direction of the target's bounding
// sphere, theta spaced by the spread and phi by the spread over sin(theta), each jittered.
void Tracer::shootPhotonsAt(const LightSource& light, const Drawn& target, PhotonPath& path) {
    const PhotonSettings& settings = *scene_.globals.photons;
    const glm::dvec3 half = (target.povrayBox.maximum - target.povrayBox.minimum) / 2.0;
    const glm::dvec3 centre = target.povrayBox.minimum + half;
    const double radius = glm::length(half);
    glm::dvec3 toCentre = centre - light.position;
    double distance = glm::length(toCentre);
    toCentre = distance > 0.0 ? toCentre / distance : glm::dvec3(0, 0, 1);
    const glm::dvec3 up = std::fabs(std::fabs(toCentre.z) - 1.0) < 0.1 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    const glm::dvec3 lightDirection = glm::normalize(light.pointAt - light.position);
    glm::dvec3 left = glm::normalize(glm::cross(light.parallel ? lightDirection : toCentre, up));
    if (std::fabs(distance) < kEpsilon) {
        left = {0, 1, 0};
        toCentre = {0, 0, 1};
    }

    double spread = target.object->photons.spacingMultiplier * path.spacing;
    if (!light.parallel) spread /= distance;
    if (spread <= 0.0) return;
    const double dtheta = light.parallel ? spread : std::atan(spread);
    double maxTheta = kPi;
    if (light.parallel) maxTheta = radius;
    else if (distance >= radius) maxTheta = std::asin(radius / distance);
    path.spread = spread;

    // The light's cone without its fading: the photons fade by the way they travel instead.
    LightSource cone = light;
    cone.fadePower = 0.0;
    // A point light's photons all start inside the same objects.
    const Interiors aroundLight = containing(light.position);
    ShootingJitter jitter(std::uint64_t(&light - scene_.lights.data()) * 1000003u +
                          std::uint64_t(&target - drawn_.data()));
    bool hitOnce = false;
    for (double theta = 0.0; theta < maxTheta; theta += dtheta) {
        path.hitTarget = false;
        double dphi = 2.0 * kPi;
        if (theta >= kEpsilon) dphi = light.parallel ? dtheta / theta : dtheta / std::sin(theta);
        const double minPhi = -kPi + dphi * jitter.next() * 0.5;
        const double maxPhi = kPi - dphi / 2.0 + (minPhi + kPi);
        for (double phi = minPhi; phi < maxPhi; phi += dphi) {
            const double jitPhi = phi + dphi * (jitter.next() - 0.5) * settings.jitter;
            const double jitTheta = theta + dtheta * (jitter.next() - 0.5) * settings.jitter;
            Ray ray{light.position, toCentre};
            if (light.parallel) {
                ray.direction = lightDirection;
                const double a = glm::dot(ray.direction, toCentre);
                ray.origin = centre + ray.direction * (-a * distance) + rotated(left * jitTheta, lightDirection, jitPhi);
            } else {
                const glm::dvec3 v = -std::sin(jitTheta) * left + std::cos(jitTheta) * toCentre;
                ray.direction = glm::normalize(rotated(v, toCentre, jitPhi));
            }
            const double attenuation = light.kind == LightKind::Point
                                           ? 1.0
                                           : lightAttenuation(cone, ray.origin + ray.direction, {-ray.direction, 1.0});
            if (attenuation < 0.00001) continue;
            RayState state;
            state.image = false;
            state.interiors = light.parallel ? containing(ray.origin) : aroundLight;
            path.depth = 0.0;
            path.level = 0;
            path.passPrevious = true;
            path.passThis = false;
            tracePhoton(ray, light.color.rgb * attenuation, 1.0, state, path);
        }
        // autostop: once the target has been hit, a ring that misses it past this share of the
        // cone ends the shooting.
        if (path.hitTarget) hitOnce = true;
        if (hitOnce && !path.hitTarget && theta > settings.autostop * maxTheta) break;
    }
}

// POV-Ray's PhotonTrace::TraceRay: before the target only pass_through objects let the photon on.
void Tracer::tracePhoton(const Ray& ray, const glm::dvec3& color, double weight, const RayState& state,
                         PhotonPath& path) const {
    if (path.level >= path.maxLevel || weight < path.adcBailout) return;
    Hit hit;
    if (!nearestHit(ray, state, hit)) return;
    ++path.level;
    const bool before = path.passPrevious;
    path.passPrevious = path.passThis;
    const auto restore = [&] {
        path.passThis = path.passPrevious;
        path.passPrevious = before;
        --path.level;
    };
    path.passThis = false;
    if (path.level == 1 || path.passPrevious) {
        const Appearance& appearance = appearances_.of(hit.primitive);
        const ObjectPhotons& photons = *appearance.photons;
        if (photons.target && appearance.topLevel == path.target) {
            path.hitTarget = true;
        } else if (photons.passThrough) {
            path.passThis = true;
        } else {
            restore();
            return;
        }
    }
    photonSurface(ray, hit, color, weight, state, path);
    restore();
}

// POV-Ray's PhotonTrace::ComputeLightedTexture: the photon is kept where it lands (after its first
// surface), then goes on through the surface and off its mirror, tinted as the surface tints light.
void Tracer::photonSurface(const Ray& ray, const Hit& hit, glm::dvec3 color, double weight, const RayState& state,
                           PhotonPath& path) const {
    const Appearance& appearance = appearances_.of(hit.primitive);
    const ObjectPhotons& photons = *appearance.photons;
    const LightSource& light = *path.light;
    glm::dvec3 rawNormal = hit.normal;
    const bool fromInside = glm::dot(rawNormal, ray.direction) > 0.0;
    if (fromInside) rawNormal = -rawNormal;
    const SurfacePoint surface = surfaceAt(ray, hit, rawNormal);
    const glm::dvec3 point = surface.point;
    const Interior* interior = appearance.interior;
    if (state.interiors.contains(interior)) color *= interiorFade(*interior, hit.distance, false);
    path.depth += hit.distance;
    if (path.level > 1 && !path.passPrevious && photons.collect) {
        // The photon's share of the light: what a light's colour gives at unit distance, spread
        // over the spacing at the distance it came.
        double fade = 1.0;
        if (light.fadePower > 0.0 && std::fabs(light.fadeDistance) > kEpsilon)
            fade = 2.0 / (1.0 + std::pow(path.depth / light.fadeDistance, light.fadePower));
        glm::dvec3 stored = color * (fade * path.spread * path.spread);
        if (!light.parallel) stored *= path.depth * path.depth;
        const glm::dvec3 back = ray.origin - point;
        const double length = glm::length(back);
        if (length > 0.0) path.map->add({point, back / length, stored});
    }

    // The texture, down to its plain layers: the heaviest of a map's blend.
    const Texture* texture = texturesAt(hit, point, fromInside).textures[0];
    glm::dvec3 texturePoint = hit.primitive->uvMapping ? uvPoint(surface) : point;
    while (texture && !texture->isPlain()) {
        glm::dvec3 local;
        const TextureBlend blend = blendAt(*texture, texturePoint, surface, local);
        const Texture* heaviest = nullptr;
        double most = -1.0;
        blend.forEach([&](const Texture& t, double w) {
            if (w > most) most = w, heaviest = &t;
        });
        texture = heaviest;
        texturePoint = local;
    }
    if (!texture) return;

    struct LayerMirror {
        const Finish* finish;
        glm::dvec3 normal;
        Reflectivity reflectivity;
    };
    std::vector<LayerMirror> mirrors;
    glm::dvec3 filter(1.0);
    double clearness = 1.0;
    const double ior = relativeIor(state, interior);
    const TextureLayers layers = layersTopFirst(*texture);
    glm::dvec3 topNormal = rawNormal;
    for (const Texture* layer : layers) {
        if (clearness <= path.adcBailout) break;
        const Finish& finish = layer->finish;
        const glm::dvec3 normal =
            layer->normal ? perturbedNormal(*layer->normal, texturePoint, rawNormal, lookup_, &surface) : rawNormal;
        if (layer == layers.front()) topNormal = normal;
        const Color pigment = pigmentColor(layer->pigment, texturePoint, lookup_, &surface);
        const double cosIncidence = -glm::dot(ray.direction, normal);
        Reflectivity reflection = reflectivity(finish.reflection, cosIncidence, ior, weight * clearness);
        if (finish.reflection.metallic != 0.0)
            reflection.color = metallicTint(finish.reflection.metallic, cosIncidence, pigment.rgb, reflection.color);
        mirrors.push_back({&finish, normal, reflection});
        filter *= transmittance(pigment);
        if (finish.conserveEnergy) filter *= glm::min(glm::dvec3(1.0), glm::dvec3(1.0) - reflection.color);
        clearness = std::min(1.0, std::fabs(greyscale(filter)));
    }

    RayState next = state;
    const double throughWeight = weight * std::max({filter.r, filter.g, filter.b, 0.0});
    if (path.passThis) {
        // A pass_through object tints the photon and lets it on unbent.
        if (!next.interiors.leave(interior)) next.interiors.enter(interior);
        tracePhoton({point, ray.direction}, color * filter, throughWeight, next, path);
        path.depth -= hit.distance;
        return;
    }

    bool totalReflection = false;
    if (photonsAllowed(photons.refraction, light.photons.refraction) && clearness > path.adcBailout) {
        // The bookkeeping of Tracer::refract: which side of which interior the photon goes to.
        double ratio = 1.0, dispersion = 1.0;
        int bands = interior->dispersionSamples;
        Interiors& inside = next.interiors;
        if (inside.empty()) {
            inside.enter(interior);
            ratio = 1.0 / interior->ior;
            dispersion = 1.0 / interior->dispersion;
        } else if (inside.innermost() == interior) {
            inside.leave(interior);
            ratio = inside.empty() ? interior->ior : interior->ior / inside.innermost()->ior;
            dispersion = inside.empty() ? interior->dispersion : interior->dispersion / inside.innermost()->dispersion;
            if (!inside.empty()) bands = std::max(bands, inside.innermost()->dispersionSamples);
        } else if (!inside.leave(interior)) {
            ratio = inside.innermost()->ior / interior->ior;
            dispersion = inside.innermost()->dispersion / interior->dispersion;
            inside.enter(interior);
        }
        const bool disperses = std::fabs(dispersion - 1.0) >= kEpsilon;
        if (std::fabs(ratio - 1.0) < kEpsilon && !disperses) {
            tracePhoton({point, ray.direction}, color * filter, throughWeight, next, path);
        } else {
            double n = glm::dot(ray.direction, topNormal);
            glm::dvec3 facing = topNormal;
            if (n <= 0.0) n = -n;
            else facing = -topNormal;
            const auto bend = [&](double r, const glm::dvec3& carried, const RayState& along) {
                double t = 1.0 + r * r * (n * n - 1.0);
                if (t < 0.0) {
                    // Total internal reflection: the light goes back untinted.
                    tracePhoton({point, mirrored(ray.direction, topNormal, rawNormal)}, carried, throughWeight, state, path);
                    return true;
                }
                t = r * n - std::sqrt(t);
                tracePhoton({point, r * ray.direction + t * facing}, carried * filter, throughWeight, along, path);
                return false;
            };
            if (!disperses) totalReflection = bend(ratio, color, next);
            else if (state.band.monochromatic()) totalReflection = bend(state.band.ior(ratio, dispersion), color, next);
            else {
                for (int band = 0; band < bands; ++band) {
                    next.band = SpectralBand::of(band, bands);
                    bend(next.band.ior(ratio, dispersion), color * next.band.hue() / double(bands), next);
                }
            }
        }
    }

    if (photonsAllowed(photons.reflection, light.photons.reflection)) {
        for (const LayerMirror& layer : mirrors) {
            if (totalReflection && glm::all(glm::lessThanEqual(glm::abs(topNormal - layer.normal), glm::dvec3(kEpsilon))))
                continue;
            const glm::dvec3& r = layer.reflectivity.color;
            if (r == glm::dvec3(0.0)) continue;
            const double exponent = layer.finish->reflection.exponent;
            const glm::dvec3 carried = r * (exponent != 1.0 ? glm::pow(color, glm::dvec3(exponent)) : color);
            // The reflectivity counts twice in the weight of a reflected photon, as in POV-Ray: the
            // weight that it has already scaled is scaled by it again.
            const double mirroredWeight = layer.reflectivity.weight * std::max({r.r, r.g, r.b});
            tracePhoton({point, mirrored(ray.direction, layer.normal, rawNormal)}, carried, mirroredWeight, state, path);
        }
    }
    path.depth -= hit.distance;
}

// POV-Ray's ComputePhotonDiffuseLight: each photon near the point lights the layer as a light from
// where it came would, its colour over the area it was gathered from. The gather is done once per
// hit, with the first layer's normal.
glm::dvec3 Tracer::photonLight(const Finish& finish, const glm::dvec3& point, const Ray& eye, const glm::dvec3& normal,
                               const glm::dvec3& rawNormal, const glm::dvec3& pigment, double layerOpacity,
                               const Appearance& appearance, std::optional<GatheredPhotons>& gathered) const {
    if (photons_.empty() || !appearance.photons->collect) return glm::dvec3(0.0);
    if (finish.diffuse == 0.0 && finish.backsideDiffuse == 0.0 && finish.specular == 0.0 && finish.phong == 0.0)
        return glm::dvec3(0.0);
    if (!gathered) gathered = photons_.gatherAdaptive(point, normal, *scene_.globals.photons);
    if (gathered->photons.empty() || gathered->radius <= 0.0) return glm::dvec3(0.0);
    glm::dvec3 sum(0.0);
    for (const Photon* photon : gathered->photons) {
        const glm::dvec3& toLight = photon->toLight;
        // Lambert's cosine is in the photons' density already; the diffuse term applies it again,
        // so it is taken out here, at most tenfold (brighter dots otherwise).
        const double cosine = std::clamp(glm::dot(rawNormal, toLight), 0.1, 1.0);
        const glm::dvec3 color = photon->color / cosine;
        bool backside = false;
        if (!appearance.doubleIlluminate && glm::dot(normal, toLight) < kEpsilon) {
            if (finish.backsideDiffuse == 0.0) continue;
            backside = true;
        }
        const double cosIncidence = glm::dot(normal, toLight);
        sum += diffuseTerm(finish, cosIncidence, backside, layerOpacity) * pigment * color;
        if (!backside) {
            auto highlight = [&](double intensity) {
                return finish.metallic > 0.0 ? intensity * metallicTint(finish.metallic, cosIncidence, pigment, color)
                                             : intensity * color;
            };
            if (finish.phong > 0.0) sum += highlight(phongTerm(finish, eye.direction, normal, toLight));
            if (finish.specular > 0.0) sum += highlight(specularTerm(finish, eye.direction, normal, toLight));
        }
    }
    return sum / (kPi * gathered->radius * gathered->radius);
}

// POV-Ray's ComputeShadowColour: light that a target refracts towards a surface collecting photons
// reaches it as photons, so the target's shadow there is full.
bool Tracer::castsPhotonShadow(const LightSource& light, const SceneObject* primitive) const {
    if (photons_.empty()) return false;
    const ObjectPhotons& photons = *appearances_.of(primitive).photons;
    if (!photons.target || photons.refraction == false || light.photons.refraction == false) return false;
    return photons.refraction.value_or(false) || light.photons.refraction.value_or(false);
}

}  // namespace povtrace
