// The offsets of a jittered area light's samples: the same for the same point, light and cell (so
// the picture cannot depend on the thread count or the run), and spread over [-0.5, 0.5) in each
// axis as evenly and independently as the uniform random numbers POV-Ray draws for them.
#include "render/area_light_jitter.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace povtrace {
namespace {

// Lit points as a 160 x 120 picture of a plane would give them, 9 cells each: 172,800 offsets.
std::vector<glm::dvec2> offsetsOverAPicture() {
    std::vector<glm::dvec2> offsets;
    for (int y = 0; y < 120; ++y)
        for (int x = 0; x < 160; ++x)
            for (int u = 0; u < 3; ++u)
                for (int v = 0; v < 3; ++v)
                    offsets.push_back(areaLightJitter({x * 0.05 - 4.0, 0.0, y * 0.05 + 1.0}, 0, u, v));
    return offsets;
}

TEST(AreaLightJitter, SameSampleSameOffset) {
    const glm::dvec3 point(1.25, -0.5, 3.0);
    EXPECT_EQ(areaLightJitter(point, 2, 3, 4), areaLightJitter(point, 2, 3, 4));
    // -0 and +0 are one point.
    EXPECT_EQ(areaLightJitter({0.0, 1.0, 2.0}, 0, 1, 1), areaLightJitter({-0.0, 1.0, 2.0}, 0, 1, 1));
}

TEST(AreaLightJitter, EachPartOfTheSampleChangesIt) {
    const glm::dvec3 point(1.25, -0.5, 3.0);
    const glm::dvec2 base = areaLightJitter(point, 2, 3, 4);
    EXPECT_NE(base, areaLightJitter(point, 1, 3, 4));  // another light
    EXPECT_NE(base, areaLightJitter(point, 2, 4, 3));  // u and v swapped
    EXPECT_NE(base, areaLightJitter(point, 2, 3, 5));
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 nudged = point;
        nudged[axis] = std::nextafter(nudged[axis], 10.0);  // one unit in the last place
        EXPECT_NE(base, areaLightJitter(nudged, 2, 3, 4)) << "axis " << axis;
    }
}

TEST(AreaLightJitter, WithinHalfACell) {
    for (const glm::dvec2& offset : offsetsOverAPicture()) {
        ASSERT_GE(offset.x, -0.5);
        ASSERT_LT(offset.x, 0.5);
        ASSERT_GE(offset.y, -0.5);
        ASSERT_LT(offset.y, 0.5);
    }
}

// Uniform: mean 0 and variance 1/12 per axis; ten equal bins equally full (chi-square with 9
// degrees of freedom below 27.9, its 0.1% point).
TEST(AreaLightJitter, UniformInEachAxis) {
    const std::vector<glm::dvec2> offsets = offsetsOverAPicture();
    const double n = double(offsets.size());
    for (int axis = 0; axis < 2; ++axis) {
        double sum = 0.0, squares = 0.0;
        std::array<int, 10> bins{};
        for (const glm::dvec2& offset : offsets) {
            sum += offset[axis];
            squares += offset[axis] * offset[axis];
            ++bins[std::size_t((offset[axis] + 0.5) * 10.0)];
        }
        EXPECT_NEAR(sum / n, 0.0, 0.005) << "axis " << axis;
        EXPECT_NEAR(squares / n, 1.0 / 12.0, 0.002) << "axis " << axis;
        double chiSquare = 0.0;
        for (int count : bins) chiSquare += (count - n / 10.0) * (count - n / 10.0) / (n / 10.0);
        EXPECT_LT(chiSquare, 27.9) << "axis " << axis;
    }
}

// u's offset says nothing of v's, nor of the neighbouring cell's or the neighbouring point's.
TEST(AreaLightJitter, Uncorrelated) {
    const std::vector<glm::dvec2> offsets = offsetsOverAPicture();
    auto correlation = [&](auto first, auto second, std::size_t count) {
        double sum = 0.0;
        for (std::size_t i = 0; i < count; ++i) sum += first(i) * second(i);
        return sum / double(count) * 12.0;  // both have variance 1/12
    };
    const std::size_t n = offsets.size();
    EXPECT_NEAR(correlation([&](std::size_t i) { return offsets[i].x; }, [&](std::size_t i) { return offsets[i].y; }, n),
                0.0, 0.02);
    // The next cell (v + 1) and the next point (9 offsets on).
    EXPECT_NEAR(correlation([&](std::size_t i) { return offsets[i].x; }, [&](std::size_t i) { return offsets[i + 1].x; },
                            n - 1),
                0.0, 0.02);
    EXPECT_NEAR(correlation([&](std::size_t i) { return offsets[i].y; }, [&](std::size_t i) { return offsets[i + 9].y; },
                            n - 9),
                0.0, 0.02);
}

}  // namespace
}  // namespace povtrace
