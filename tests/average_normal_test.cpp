// normal { average normal_map { [W NORMAL] ... } }: the weighted mean of the entries' normals, worked
// out by hand from quilted's own formula (see pattern_bumps_test.cpp).

#include "texture/normal_perturbation.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <memory>

namespace povtrace {
namespace {

std::shared_ptr<const Normal> normalOf(PatternKind kind, double amount) {
    auto normal = std::make_shared<Normal>();
    normal->pattern = makePattern(kind);
    normal->amount = amount;
    return normal;
}

Normal averageOf(double firstWeight, double secondWeight) {
    Normal average;
    average.pattern = makePattern(PatternKind::Average);
    NormalMap map;
    map.entries.push_back({firstWeight, normalOf(PatternKind::Quilted, 2.0)});
    map.entries.push_back({secondWeight, normalOf(PatternKind::Bumps, 0.0)});  // leaves the normal
    average.map = map;
    return average;
}

TEST(AverageNormal, IsTheWeightedMeanOfItsEntries) {
    // At (0.75, 0.5, 0.5) quilted 2 tilts -z to (p, 0, -1) normalised, p = 2 * 0.578125 / sqrt(3/4) / 4.
    const double push = 2.0 * 0.578125 * 1.154700538 * 0.25;
    const glm::dvec3 quilted = glm::normalize(glm::dvec3(push, 0, -1));
    const glm::dvec3 flat(0, 0, -1);
    const glm::dvec3 bent = perturbedNormal(averageOf(3.0, 1.0), {0.75, 0.5, 0.5}, flat, LookupSettings{});
    const glm::dvec3 expected = glm::normalize((3.0 * quilted + 1.0 * flat) / 4.0);
    EXPECT_NEAR(bent.x, expected.x, 1e-7);
    EXPECT_NEAR(bent.y, expected.y, 1e-7);
    EXPECT_NEAR(bent.z, expected.z, 1e-7);
}

TEST(AverageNormal, EqualWeightsGiveTheMidpoint) {
    const double push = 2.0 * 0.578125 * 1.154700538 * 0.25;
    const glm::dvec3 quilted = glm::normalize(glm::dvec3(push, 0, -1));
    const glm::dvec3 bent = perturbedNormal(averageOf(1.0, 1.0), {0.75, 0.5, 0.5}, {0, 0, -1}, LookupSettings{});
    const glm::dvec3 expected = glm::normalize(quilted + glm::dvec3(0, 0, -1));
    EXPECT_NEAR(bent.x, expected.x, 1e-7);
    EXPECT_NEAR(bent.z, expected.z, 1e-7);
}

}  // namespace
}  // namespace povtrace
