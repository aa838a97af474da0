#include "render/media.h"

#include "texture/pigment_color.h"

#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;         // POV-Ray's EPSILON
constexpr double kSmallTolerance = 1e-3;   // POV-Ray's SMALL_TOLERANCE: a beam must reach past it
constexpr double kMaxDistance = 1e7;       // POV-Ray's MAX_DISTANCE: where an open cone or beam "ends"

double colorDistance(const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 d = glm::abs(a - b);
    return d.r + d.g + d.b;
}

// A stretch of the ray that the lights reach or not.
struct LitStretch {
    bool lit;
    double from, to;
};

// A sampling interval and what its samples have gathered: optical depth and light (sums over the
// samples), and the sum of the light's squares for the variance of methods 1 and 2.
struct Interval {
    bool lit;
    double from, length;
    glm::dvec3 opticalDepth{0.0};
    glm::dvec3 light{0.0};
    glm::dvec3 lightSquared{0.0};
    int samples = 0;
};

// A light reaching part of the ray: the part [from, to].
struct ReachingLight {
    std::size_t index;
    double from, to;
};

// One medium with what POV-Ray derives from it after parsing.
struct Medium {
    const Media* media;
    glm::dvec3 extinction;
    glm::dvec3 scattering;
};

class Integrator {
public:
    Integrator(const std::vector<const Media*>& media, const MediaStretch& stretch, const LightReaching& reaching,
               const LookupSettings& settings, const std::function<double()>& random)
        : stretch_(stretch), reaching_(reaching), settings_(settings), random_(random) {
        for (const Media* m : media) {
            const glm::dvec3 scattering = m->hasScattering ? m->scattering.color : glm::dvec3(0.0);
            media_.push_back({m, m->absorption + m->scattering.extinction * scattering, scattering});
        }
    }

    MediaEffect run(const std::vector<LightSource>& lights) {
        const Media* leading = media_.front().media;
        double aaThreshold = HUGE_VAL;
        bool useExtinction = false;
        // A shadow ray through media whose densities are all plain needs one sample per interval.
        bool constantShadow = stretch_.shadowRay;
        for (const Medium& m : media_) {
            if (m.media->intervals > leading->intervals) leading = m.media;
            aaThreshold = std::min(aaThreshold, m.media->aaThreshold);
            useExtinction = useExtinction || m.extinction != glm::dvec3(0.0);
            useScattering_ = useScattering_ || m.scattering != glm::dvec3(0.0);
            for (const Pigment& density : m.media->densities) constantShadow = constantShadow && density.isPlain();
        }
        if (stretch_.shadowRay && !useExtinction) return {};
        leading_ = leading;
        aaThreshold_ = aaThreshold;

        std::vector<LitStretch> stretches;
        if (!stretch_.shadowRay) stretches = litStretches(lights);
        if (stretches.empty()) stretches.push_back({false, 0.0, stretch_.depth});
        std::vector<Interval> intervals = samplingIntervals(stretches);
        if (intervals.front().from > 0.0) intervals.insert(intervals.begin(), {false, 0.0, intervals.front().from});
        const double end = intervals.back().from + intervals.back().length;
        if (end < stretch_.depth) intervals.push_back({false, end, stretch_.depth - end});

        if (leading->method == 3 && !constantShadow) sampleAdaptively(intervals);
        else sampleRegularly(intervals, constantShadow);
        return combine(intervals);
    }

private:
    // The stretches of the ray each light reaches, merged, with the gaps between them
    // (ComputeMediaLightInterval: the starts and the ends are sorted each on their own).
    std::vector<LitStretch> litStretches(const std::vector<LightSource>& lights) {
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const LightSource& light = lights[i];
            // A shadowless (fill) light lights no medium.
            if (!light.mediaInteraction || light.shadowless) continue;
            double from = 0.0, to = stretch_.depth;
            bool reaches = true;
            if (light.kind == LightKind::Spotlight) {
                reaches = spotlightInterval(light, stretch_.ray, from, to) && from < stretch_.depth && to > kSmallTolerance;
            } else if (light.kind == LightKind::Cylinder) {
                reaches = cylinderLightInterval(light, stretch_.ray, from, to) && from < stretch_.depth &&
                          to > kSmallTolerance;
            }
            if (reaches) lights_.push_back({i, std::max(from, 0.0), std::min(to, stretch_.depth)});
        }
        std::vector<LitStretch> stretches;
        if (lights_.empty()) return stretches;
        std::vector<double> starts, ends;
        for (const ReachingLight& light : lights_) {
            starts.push_back(light.from);
            ends.push_back(light.to);
        }
        std::sort(starts.begin(), starts.end());
        std::sort(ends.begin(), ends.end());
        if (starts[0] > 0.0) stretches.push_back({false, 0.0, starts[0]});
        stretches.push_back({true, starts[0], ends[0]});
        for (std::size_t i = 1; i < starts.size(); ++i) {
            if (starts[i] > stretches.back().to) {
                const double gapFrom = stretches.back().to;
                stretches.push_back({false, gapFrom, starts[i]});
                stretches.push_back({true, starts[i], ends[i]});
            } else if (ends[i] > stretches.back().to) {
                stretches.back().to = ends[i];
            }
        }
        if (stretches.back().to < stretch_.depth) stretches.push_back({false, stretches.back().to, stretch_.depth});
        return stretches;
    }

    // ComputeMediaSampleInterval: at least `intervals` intervals, shared among the stretches by
    // `ratio` (lit ones get ratio, dark ones 1 - ratio), at least one each.
    std::vector<Interval> samplingIntervals(const std::vector<LitStretch>& stretches) const {
        const Media& leading = *leading_;
        const std::size_t count = std::max(std::size_t(leading.intervals), stretches.size());
        std::vector<Interval> intervals;
        const auto split = [&](const LitStretch& s, std::size_t n) {
            const double delta = (s.to - s.from) / double(n);
            for (std::size_t j = 0; j < n; ++j) intervals.push_back({s.lit, s.from + delta * double(j), delta});
        };
        if (stretches.size() == 1) {
            const bool constant = leading.densities.empty();
            split(stretches[0], !stretches[0].lit && constant ? 1 : count);
            return intervals;
        }
        double sum = 0.0;
        for (const LitStretch& s : stretches) sum += s.lit ? leading.ratio : 1.0 - leading.ratio;
        std::size_t remaining = count;
        for (std::size_t i = 0; i < stretches.size(); ++i) {
            const double weight = stretches[i].lit ? leading.ratio : 1.0 - leading.ratio;
            std::size_t n = std::size_t(weight / sum * double(count)) + 1;
            const std::size_t most = remaining - stretches.size() + i + 1;
            n = std::min(n, most);
            split(stretches[i], n);
            remaining -= n;
        }
        return intervals;
    }

    glm::dvec3 densityAt(const Media& media, const glm::dvec3& point) const {
        glm::dvec3 density(1.0);
        for (const Pigment& pigment : media.densities) {
            // Nothing multiplies a zero back: the later (often costlier, turbulent) densities are
            // not looked up where an earlier one is empty.
            if (density == glm::dvec3(0.0)) break;
            density *= pigmentColor(pigment, point, settings_).rgb;
        }
        return density;
    }

    // One sample at `fraction` of the interval (ComputeOneMediaSample): the light it adds over the
    // whole interval and the optical depth it estimates for it. Method 3 attenuates within the
    // interval later and keeps no sums; the others keep them here.
    void sample(Interval& interval, double fraction, int method, glm::dvec3& light, glm::dvec3& opticalDepth) const {
        const double offset = fraction * interval.length;
        const double at = interval.from + offset;
        const glm::dvec3 point = stretch_.ray.at(at);
        glm::dvec3 extinction(0.0), emission(0.0), scattering(0.0);
        for (const Medium& m : media_) {
            const glm::dvec3 density = densityAt(*m.media, point);
            extinction += density * m.extinction;
            if (!stretch_.shadowRay) {
                emission += density * m.media->emission;
                scattering += density * m.scattering;
            }
        }
        opticalDepth = extinction * interval.length;
        if (method != 3) interval.opticalDepth += opticalDepth;
        if (!stretch_.shadowRay && useScattering_ && interval.lit) {
            for (const ReachingLight& reaching : lights_) {
                if (at < reaching.from || at > reaching.to) continue;
                glm::dvec3 color, towards;
                if (!reaching_(reaching.index, point, color, towards)) continue;
                const double cosine = glm::dot(towards, stretch_.ray.direction);
                double phase = 0.0;
                for (const Medium& m : media_) phase += scatteringPhase(m.media->scattering, cosine);
                phase /= double(media_.size());
                emission += phase * scattering * color;
            }
        }
        if (method == 3) {
            light = emission * interval.length;
        } else {
            // As POV-Ray does: as if the extinction were the same all over the interval.
            light = emission * interval.length * glm::exp(-extinction * offset);
            interval.light += light;
            interval.lightSquared += light * light;
        }
        ++interval.samples;
    }

    // ComputeOneMediaSampleRecursive: the mean over [from, to] of the light and the optical depth,
    // from the samples at its ends and one in its middle, halving either half whose ends differ by
    // more than aa_threshold while `depth` lasts. The ends count twice as much as the middle.
    void refine(Interval& interval, double from, double to, const glm::dvec3& lightFrom, const glm::dvec3& lightTo,
                const glm::dvec3& depthFrom, const glm::dvec3& depthTo, int depth, glm::dvec3& light,
                glm::dvec3& opticalDepth) const {
        const double jitter = leading_->jitter;
        double middle = 0.5 * (from + to);
        if (jitter != 0.0) middle += jitter * (to - from) * (random_() - 0.5);
        glm::dvec3 lightMiddle, depthMiddle;
        sample(interval, middle, 3, lightMiddle, depthMiddle);
        if (depth <= 0) {
            light = (lightFrom + lightMiddle + lightTo) / 3.0;
            opticalDepth = (depthFrom + depthMiddle + depthTo) / 3.0;
            return;
        }
        const double halfway = 0.5 * (from + to);
        glm::dvec3 halfLight, halfDepth;
        if (colorDistance(lightFrom, lightMiddle) > aaThreshold_) {
            refine(interval, from, halfway, lightFrom, lightMiddle, depthFrom, depthMiddle, depth - 1, halfLight, halfDepth);
            light = halfLight / 2.0;
            opticalDepth = halfDepth / 2.0;
        } else {
            light = lightFrom / 3.0 + lightMiddle / 6.0;
            opticalDepth = depthFrom / 3.0 + depthMiddle / 6.0;
        }
        if (colorDistance(lightMiddle, lightTo) > aaThreshold_) {
            refine(interval, halfway, to, lightMiddle, lightTo, depthMiddle, depthTo, depth - 1, halfLight, halfDepth);
            light += halfLight / 2.0;
            opticalDepth += halfDepth / 2.0;
        } else {
            light += lightMiddle / 6.0 + lightTo / 3.0;
            opticalDepth += depthMiddle / 6.0 + depthTo / 3.0;
        }
    }

    // Method 3 (ComputeMediaAdaptiveSampling), as the POV-Ray 3.7.0 that the pictures are compared
    // with does it (measured with step densities along a ray, since its source differs from the
    // published one here): `parts` sub-intervals refined in order, max(2, samples / 2 + 1) of them,
    // their ends 1 / (parts + 1) of the interval apart from its start (so the last stretch of the
    // interval goes unsampled), each one's light dimmed by the optical depth of those before it as
    // if each covered 1 / parts of the interval.
    void sampleAdaptively(std::vector<Interval>& intervals) const {
        const Media& leading = *leading_;
        const int parts = std::max(2, leading.minimumSamples / 2 + 1);
        const double step = 1.0 / double(parts + 1);
        const double share = 1.0 / double(parts);
        const auto jittered = [&](double at) {
            return leading.jitter != 0.0 ? at + step * leading.jitter * (random_() - 0.5) : at;
        };
        for (Interval& interval : intervals) {
            glm::dvec3 lightFrom, depthFrom;
            sample(interval, jittered(0.0), 3, lightFrom, depthFrom);
            interval.light = glm::dvec3(0.0);
            interval.opticalDepth = glm::dvec3(0.0);
            double from = 0.0;
            for (int j = 1; j <= parts; ++j) {
                const double to = from + step;
                glm::dvec3 lightTo, depthTo, light, opticalDepth;
                sample(interval, jittered(to), 3, lightTo, depthTo);
                refine(interval, from, to, lightFrom, lightTo, depthFrom, depthTo, leading.aaLevel - 1, light, opticalDepth);
                interval.light += light * glm::exp(-interval.opticalDepth * share);
                interval.opticalDepth += opticalDepth;
                lightFrom = lightTo;
                depthFrom = depthTo;
                from = to;
            }
            interval.samples = parts;
        }
    }

    // Methods 1 and 2 (ComputeMediaRegularSampling): `samples` samples per interval, at random
    // places (method 1, and method 3 for shadow rays through plain media) or evenly spaced and
    // jittered (method 2).
    void sampleRegularly(std::vector<Interval>& intervals, bool constantShadow) const {
        const Media& leading = *leading_;
        const int samples = leading.minimumSamples;
        glm::dvec3 light, opticalDepth;
        for (Interval& interval : intervals) {
            for (int j = 0; j < samples; ++j) {
                if (leading.method == 2) {
                    double at = (j + 0.5) / samples;
                    if (leading.jitter != 0.0) at += random_() * leading.jitter / samples;
                    sample(interval, at, 2, light, opticalDepth);
                } else {
                    sample(interval, random_(), 1, light, opticalDepth);
                }
                if (constantShadow) break;
            }
        }
        // POV-Ray adds samples while the variance exceeds a chi-square threshold up to the maximum
        // (samples MIN, MAX with confidence and variance); that is not done here yet.
    }

    // ComputeMediaColour: each interval's mean light dimmed by the intervals before it.
    static MediaEffect combine(const std::vector<Interval>& intervals) {
        glm::dvec3 opticalDepth(0.0), emitted(0.0);
        for (const Interval& interval : intervals) {
            const double n = 1.0 / double(interval.samples);
            emitted += interval.light * n * glm::exp(-opticalDepth);
            opticalDepth += interval.opticalDepth * n;
        }
        return {glm::exp(-opticalDepth), emitted};
    }

    std::vector<Medium> media_;
    const MediaStretch& stretch_;
    const LightReaching& reaching_;
    const LookupSettings& settings_;
    const std::function<double()>& random_;
    const Media* leading_ = nullptr;
    double aaThreshold_ = HUGE_VAL;
    bool useScattering_ = false;
    std::vector<ReachingLight> lights_;
};

}  // namespace

double scatteringPhase(const Scattering& scattering, double cosine) {
    switch (scattering.type) {
    case 2: return 0.576655375 * (1.0 + 9.0 * std::pow(0.5 * (1.0 + cosine), 8.0));     // Mie, hazy
    case 3: return 0.495714547 * (1.0 + 50.0 * std::pow(0.5 * (1.0 + cosine), 32.0));   // Mie, murky
    case 4: return 0.799372013 * (1.0 + cosine * cosine);                                // Rayleigh
    case 5: {                                                                             // Henyey-Greenstein
        const double g = scattering.eccentricity;
        return (1.0 - g * g) / std::pow(1.0 + g * g - 2.0 * g * cosine, 1.5);
    }
    default: return 1.0;  // isotropic
    }
}

MediaEffect integrateMedia(const std::vector<const Media*>& media, const MediaStretch& stretch,
                           const std::vector<LightSource>& lights, const LightReaching& reaching,
                           const LookupSettings& settings, const std::function<double()>& random) {
    if (media.empty() || !(stretch.depth > 0.0)) return {};
    Integrator integrator(media, stretch, reaching, settings, random);
    return integrator.run(lights);
}

namespace {

glm::dvec3 beamDirection(const LightSource& light) {
    const glm::dvec3 d = light.pointAt - light.position;
    const double length = glm::length(d);
    return length > kEpsilon ? d / length : d;
}

}  // namespace

bool spotlightInterval(const LightSource& light, const Ray& ray, double& from, double& to) {
    const double cosFalloff = std::cos(light.falloff * std::numbers::pi / 180.0);
    const double m = 1.0 / (cosFalloff * cosFalloff);
    const glm::dvec3 axis = beamDirection(light);
    const glm::dvec3 v = ray.origin - light.position;
    const double k1 = glm::dot(ray.direction, axis);
    const double k2 = glm::dot(v, axis);
    const double l = glm::length(v);
    const bool viewpointInCone = l > kEpsilon && k2 / l >= cosFalloff;
    if (k1 <= 0.0 && k2 < 0.0) return false;
    const double k3 = glm::dot(v, ray.direction);
    const double k4 = glm::dot(v, v);
    const double a = 1.0 - k1 * k1 * m;
    const double b = k3 - k1 * k2 * m;
    const double c = k4 - k2 * k2 * m;
    if (a != 0.0) {
        double d = b * b - a * c;
        if (d > kEpsilon) {
            d = std::sqrt(d);
            double t1 = (-b + d) / a, t2 = (-b - d) / a;
            if (t1 > t2) std::swap(t1, t2);
            const double l1 = k2 + t1 * k1, l2 = k2 + t2 * k1;
            if (l1 <= 0.0 && l2 <= 0.0) return false;
            if (l1 <= 0.0 || l2 <= 0.0) {
                if (l1 <= 0.0) {
                    if (viewpointInCone) {
                        t1 = 0.0;
                        t2 = t2 > 0.0 ? t2 : kMaxDistance;
                    } else {
                        t1 = t2;
                        t2 = kMaxDistance;
                    }
                } else if (viewpointInCone) {
                    t2 = t1;
                    t1 = 0.0;
                } else {
                    t2 = kMaxDistance;
                }
            }
            from = t1;
            to = t2;
            return true;
        }
        if (d > -kEpsilon) {
            if (viewpointInCone) {
                from = 0.0;
                to = -b / a;
            } else {
                from = -b / a;
                to = kMaxDistance;
            }
            return true;
        }
        return false;
    }
    if (viewpointInCone) {
        from = 0.0;
        to = -c / b;
        return true;
    }
    return false;
}

bool cylinderLightInterval(const LightSource& light, const Ray& ray, double& from, double& to) {
    const glm::dvec3 axis = beamDirection(light);
    const glm::dvec3 v = ray.origin - light.position;
    const double k1 = glm::dot(ray.direction, axis);
    const double k2 = glm::dot(v, axis);
    if (k1 <= 0.0 && k2 < 0.0) return false;
    const double a = 1.0 - k1 * k1;
    if (a == 0.0) return false;
    const double k3 = glm::dot(v, ray.direction);
    const double k4 = glm::dot(v, v);
    const double b = k3 - k1 * k2;
    const double c = k4 - k2 * k2 - light.falloff * light.falloff;
    double d = b * b - a * c;
    if (!(d > kEpsilon)) return false;
    d = std::sqrt(d);
    double t1 = (-b + d) / a, t2 = (-b - d) / a;
    if (t1 > t2) std::swap(t1, t2);
    const double l1 = k2 + t1 * k1, l2 = k2 + t2 * k1;
    if (l1 <= 0.0 && l2 <= 0.0) return false;
    if (l1 <= 0.0) t1 = 0.0;
    else if (l2 <= 0.0) t2 = (kMaxDistance - k2) / k1;
    from = t1;
    to = t2;
    return true;
}

}  // namespace povtrace
