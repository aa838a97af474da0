// Radiosity's pieces against values worked out by hand from POV-Ray 3.7's definitions: the Halton
// direction pool, the reuse weight of a cached sample, the cache's lookup, the per-bounce settings,
// the pretrace's spacings, and what the parser reads from global_settings { radiosity { } }.

#include "lexer/diagnostic.h"
#include "parser/parser.h"
#include "render/radiosity.h"
#include "render/radiosity_cache.h"
#include "render/radiosity_directions.h"
#include "render/radiosity_pretrace.h"

#include <glm/geometric.hpp>
#include "tests/scene_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace povtrace {
namespace {

constexpr double kTight = 1e-12;

TEST(RadiosityDirections, RadicalInverseStartsAtOne) {
    EXPECT_NEAR(radicalInverse(0, 2), 0.5, kTight);   // 1 = 1b
    EXPECT_NEAR(radicalInverse(1, 2), 0.25, kTight);  // 2 = 10b
    EXPECT_NEAR(radicalInverse(2, 2), 0.75, kTight);  // 3 = 11b
    EXPECT_NEAR(radicalInverse(0, 3), 1.0 / 3, kTight);
    EXPECT_NEAR(radicalInverse(1, 3), 2.0 / 3, kTight);
    EXPECT_NEAR(radicalInverse(2, 3), 1.0 / 9, kTight);  // 3 = 10 in base 3
}

TEST(RadiosityDirections, FirstDirectionIsHaltonLiftedOntoTheHemisphere) {
    const RadiosityDirections directions(1600);
    ASSERT_EQ(directions.size(), 1600u);
    // r = sqrt(1/2), angle = 2 pi / 3: x = r cos, z = r sin, y = sqrt(1 - r^2).
    const glm::dvec3 d = directions[0];
    EXPECT_NEAR(d.x, std::sqrt(0.5) * -0.5, kTight);
    EXPECT_NEAR(d.z, std::sqrt(0.5) * std::sqrt(3.0) / 2.0, kTight);
    EXPECT_NEAR(d.y, std::sqrt(0.5), kTight);
    EXPECT_EQ(directions[1600].x, directions[0].x);  // the pool cycles
}

TEST(RadiosityDirections, UnitLengthAboveTheSurfaceAndCosineWeighted) {
    const RadiosityDirections directions(1600);
    double meanCos = 0.0;
    for (std::size_t i = 0; i < directions.size(); ++i) {
        EXPECT_NEAR(glm::length(directions[i]), 1.0, 1e-9);
        EXPECT_GE(directions[i].y, 0.0);
        meanCos += directions[i].y;
    }
    // For a density proportional to cos(theta) the mean of cos(theta) is 2/3.
    EXPECT_NEAR(meanCos / double(directions.size()), 2.0 / 3.0, 2e-3);
}

RadiositySample sampleAt(const glm::dvec3& point, const glm::dvec3& illuminance = glm::dvec3(1.0)) {
    RadiositySample s;
    s.point = point;
    s.normal = {0, 1, 0};
    s.toNearest = {0, 1, 0};
    s.illuminance = illuminance;
    s.harmonicMeanDistance = 1.0;
    s.nearestDistance = 1.0;
    return s;
}

TEST(RadiosityReuse, LinearInThePretraceSmoothInTheFinalRender) {
    const RadiositySample s = sampleAt({0, 0, 0});
    // Half a harmonic-mean distance away, same normal: error 0.5, t = 0.5 / 1.8.
    const double t = 0.5 / 1.8;
    EXPECT_NEAR(reuseWeight(s, {0.5, 0, 0}, {0, 1, 0}, 1.8, false), 1.0 - t, kTight);
    EXPECT_NEAR(reuseWeight(s, {0.5, 0, 0}, {0, 1, 0}, 1.8, true), 1.0 - 2.0 * t * t, kTight);
    // t = 1.2 / 1.8 = 2/3 lies in the sigmoid's second half: 2 (1 - t)^2.
    EXPECT_NEAR(reuseWeight(s, {1.2, 0, 0}, {0, 1, 0}, 1.8, true), 2.0 / 9.0, kTight);
    EXPECT_EQ(reuseWeight(s, {2.0, 0, 0}, {0, 1, 0}, 1.8, false), 0.0);  // beyond the bound
}

TEST(RadiosityReuse, TurnedNormalAddsTwiceTheRootOfOneMinusCos) {
    const RadiositySample s = sampleAt({0, 0, 0});
    const glm::dvec3 turned{std::sqrt(0.75), 0.5, 0.0};  // 60 degrees off: cos 0.5
    EXPECT_NEAR(reuseWeight(s, {0, 0, 0}, turned, 1.8, false), 1.0 - 2.0 * std::sqrt(0.5) / 1.8, kTight);
    // Quality scales the weight.
    RadiositySample poor = s;
    poor.quality = 0.5;
    EXPECT_NEAR(reuseWeight(poor, {0, 0, 0}, turned, 1.8, false), 0.5 * (1.0 - 2.0 * std::sqrt(0.5) / 1.8), kTight);
}

TEST(RadiosityReuse, ReachShrinksTowardsTheNearestSurface) {
    RadiositySample s = sampleAt({0, 0, 0});
    s.toNearest = {1, 0, 0};
    s.nearestDistance = 0.2;
    // Along toNearest the radius is the nearest distance: 0.5 >= 0.2 * 1.8.
    EXPECT_EQ(reuseWeight(s, {0.5, 0, 0}, {0, 1, 0}, 1.8, false), 0.0);
    // Across it the harmonic mean still holds.
    EXPECT_NEAR(reuseWeight(s, {0, 0, 0.5}, {0, 1, 0}, 1.8, false), 1.0 - 0.5 / 1.8, kTight);
}

TEST(RadiosityReuse, SampleInFrontOfThePointIsNotReused) {
    const RadiositySample s = sampleAt({0, 0, 0});
    const double d = std::sqrt(0.5);  // at (0.5, +-0.5, 0): error sqrt(0.5)
    EXPECT_NEAR(reuseWeight(s, {0.5, 0.5, 0}, {0, 1, 0}, 1.8, false), 1.0 - d / 1.8, kTight);
    EXPECT_EQ(reuseWeight(s, {0.5, -0.5, 0}, {0, 1, 0}, 1.8, false), 0.0);
}

TEST(RadiosityCacheLookup, WeightedMeanOfTheSamplesThatReach) {
    RadiosityCache cache;
    cache.add(sampleAt({0, 0, 0}, {1, 0, 0}), 1.8);
    cache.add(sampleAt({1, 0, 0}, {0, 1, 0}), 1.8);
    RadiositySample other = sampleAt({0.5, 0, 0}, {0, 0, 1});
    other.bounce = 1;  // another bounce depth's: never mixed in
    cache.add(other, 1.8);
    const RadiosityReuse found = cache.find({0.5, 0, 0}, {0, 1, 0}, 1.8, 0, false);
    EXPECT_NEAR(found.weight, 2.0 * (1.0 - 0.5 / 1.8), kTight);
    EXPECT_NEAR(found.illuminance.r, 0.5, kTight);
    EXPECT_NEAR(found.illuminance.g, 0.5, kTight);
    EXPECT_NEAR(found.illuminance.b, 0.0, kTight);
}

TEST(RadiosityCacheLookup, AppendKeepsTheOrderAndTheSizes) {
    RadiosityCache block, shared;
    block.add(sampleAt({0, 0, 0}, {1, 0, 0}), 1.8);
    block.add(sampleAt({1, 0, 0}, {0, 1, 0}), 1.8);
    shared.append(block);
    EXPECT_EQ(shared.size(), 2u);
    const RadiosityReuse found = shared.find({0.5, 0, 0}, {0, 1, 0}, 1.8, 0, false);
    EXPECT_NEAR(found.weight, 2.0 * (1.0 - 0.5 / 1.8), kTight);
    EXPECT_NEAR(found.illuminance.r, 0.5, kTight);
}

TEST(RadiosityCacheLookup, FindsALargeSampleFiledAtAnotherSize) {
    RadiosityCache cache;
    RadiositySample big = sampleAt({10, 0, 0}, {0.25, 0.5, 1});
    big.harmonicMeanDistance = 10.0;
    big.nearestDistance = 10.0;
    cache.add(big, 18.0);
    cache.add(sampleAt({-5, 0, 0}), 1.8);  // far out of its own reach
    const RadiosityReuse found = cache.find({2, 0, 0}, {0, 1, 0}, 1.8, 0, false);
    EXPECT_NEAR(found.weight, 1.0 - 0.8 / 1.8, kTight);  // 8 away, error 8 / 10
    EXPECT_NEAR(found.illuminance.b, 1.0, kTight);
    EXPECT_EQ(cache.find({100, 0, 0}, {0, 1, 0}, 1.8, 0, false).weight, 0.0);
}

TEST(RadiosityBounces, HalfTheRaysTwiceTheErrorPerBounce) {
    RadiositySettings settings;  // count 35, nearest_count 5, brightness 1
    settings.recursionLimit = 4;
    const std::vector<RadiosityBounce> b = radiosityBounces(settings);
    ASSERT_EQ(b.size(), 4u);
    EXPECT_EQ(b[0].raysPerSample, 35);
    EXPECT_EQ(b[1].raysPerSample, 17);
    EXPECT_EQ(b[2].raysPerSample, 8);
    EXPECT_EQ(b[3].raysPerSample, 5);  // 4.375, but never under 5
    EXPECT_EQ(b[0].reuseCount, 5);
    EXPECT_EQ(b[1].reuseCount, 2);
    EXPECT_EQ(b[2].reuseCount, 1);
    EXPECT_EQ(b[2].errorBoundFactor, 4.0);
    EXPECT_EQ(b[0].traceLevel, 1);
    EXPECT_EQ(b[1].traceLevel, 3);
    EXPECT_EQ(b[2].traceLevel, 4);
    EXPECT_NEAR(b[1].weight, 0.25, kTight);
    EXPECT_NEAR(b[1].maxReuseFactor, 0.4, kTight);
    EXPECT_EQ(b[1].octreeOverfill, 8.0);
}

TEST(RadiosityPretrace, SpacingsHalveFromStartToEnd) {
    RadiositySettings settings;  // pretrace_start 0.08, pretrace_end 0.04
    std::vector<double> s = pretraceSpacings(settings, 160, 120);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_NEAR(s[0], 12.8, kTight);
    EXPECT_NEAR(s[1], 6.4, kTight);
    settings.pretraceEnd = 0.005;  // 0.8 pixels: held at 1; log2(12.8) = 3.68 gives 5 passes
    s = pretraceSpacings(settings, 160, 120);
    ASSERT_EQ(s.size(), 5u);
    EXPECT_NEAR(s[3], 1.6, kTight);
    EXPECT_NEAR(s[4], 1.0, kTight);
}

TEST(RadiosityPretrace, PositionsStartEachSquareAndSitAtItsMiddle) {
    std::vector<std::pair<double, double>> at;  // 8 pixels apart on a block of 32x16
    forEachPretracePosition(8.0, 0, 0, 32, 16, [&](double x, double y) { at.emplace_back(x, y); });
    ASSERT_EQ(at.size(), 8u);  // 4 across, 2 down
    EXPECT_NEAR(at[0].first, 3.5, kTight);
    EXPECT_NEAR(at[0].second, 3.5, kTight);
    EXPECT_NEAR(at[5].first, 11.5, kTight);
    EXPECT_NEAR(at[5].second, 11.5, kTight);
    // A block that does not start on the spacing's grid starts at the grid's next line.
    at.clear();
    forEachPretracePosition(6.4, 30, 0, 62, 6, [&](double x, double y) { at.emplace_back(x, y); });
    ASSERT_EQ(at.size(), 5u);  // x = 32, 38.4, .. 57.6 (ceil(29.5 / 6.4) = 5 lines in); y = 0
    EXPECT_NEAR(at[0].first, 32.0 + 2.7, 1e-9);
    EXPECT_NEAR(at[0].second, 2.7, 1e-9);
}

Scene parse(const std::string& text) { return parseSceneText(text).scene; }

TEST(RadiositySettingsParse, DefaultsAndValues) {
    EXPECT_FALSE(parse("global_settings { assumed_gamma 1 }").globals.radiosity);
    const Scene defaults = parse("global_settings { radiosity { } }");
    ASSERT_TRUE(defaults.globals.radiosity);
    EXPECT_EQ(defaults.globals.radiosity->count, 35);
    EXPECT_EQ(defaults.globals.radiosity->errorBound, 1.8);
    EXPECT_EQ(defaults.globals.radiosity->recursionLimit, 2);
    const Scene set = parse(
        "global_settings { radiosity { count 50, 400 error_bound 0.5 nearest_count 3 recursion_limit 1 "
        "gray_threshold 0.2 brightness 2 normal on always_sample off maximum_reuse 0.01 } }");
    const RadiositySettings& r = *set.globals.radiosity;
    EXPECT_EQ(r.count, 50);
    EXPECT_EQ(r.directionPoolSize, 400);
    EXPECT_EQ(r.errorBound, 0.5);
    EXPECT_EQ(r.nearestCount, 3);
    EXPECT_EQ(r.recursionLimit, 1);
    EXPECT_EQ(r.grayThreshold, 0.2);
    EXPECT_EQ(r.brightness, 2.0);
    EXPECT_TRUE(r.normal);
    EXPECT_FALSE(r.alwaysSample);
    // minimum_reuse left at its default, more than half maximum_reuse: lowered to half of it.
    EXPECT_NEAR(r.minimumReuse, 0.005, kTight);
}

}  // namespace
}  // namespace povtrace
