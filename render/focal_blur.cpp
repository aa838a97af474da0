#include "render/focal_blur.h"

#include "render/chi_square.h"
#include "render/jitter.h"
#include "scene/hash_table.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>

namespace povtrace {

namespace {

// POV-Ray 3.7's lens grids (tracepixel.cpp), reproduced so that its rays leave from the same lens
// points in the same order; see NOTICE. A square of 4, then hexagonal grids of 7, 19 and 37 points
// taken in rounds (the round sizes end with 0), each with the jitter that fills its cells.
constexpr std::array<glm::dvec2, 4> kSquareGrid = {{{-0.25, 0.25}, {0.25, 0.25}, {-0.25, -0.25}, {0.25, -0.25}}};

constexpr std::array<glm::dvec2, 7> kHexGrid7 = {{{-0.288675, 0.0}, {0.0, 0.0}, {0.288675, 0.0}, {-0.144338, 0.25},
                                                   {-0.144338, -0.25}, {0.144338, 0.25}, {0.144338, -0.25}}};
constexpr int kHexRounds7[] = {7, 0};
constexpr double kHexJitter7 = 0.144338;

constexpr std::array<glm::dvec2, 19> kHexGrid19 = {{
    {-0.192450, 0.333333}, {-0.192450, -0.333333}, {0.192450, 0.333333}, {0.192450, -0.333333}, {0.384900, 0.0},
    {-0.384900, 0.0}, {0.0, 0.0},
    {0.0, 0.333333}, {0.0, -0.333333}, {-0.288675, 0.166667}, {-0.288675, -0.166667}, {0.288675, 0.166667},
    {0.288675, -0.166667},
    {-0.096225, 0.166667}, {-0.096225, -0.166667}, {0.096225, 0.166667}, {0.096225, -0.166667}, {-0.192450, 0.0},
    {0.192450, 0.0},
}};
constexpr int kHexRounds19[] = {7, 6, 6, 0};
constexpr double kHexJitter19 = 0.096225;

constexpr std::array<glm::dvec2, 37> kHexGrid37 = {{
    {0.0, 0.0}, {-0.216506, 0.375}, {0.216506, -0.375}, {-0.216506, -0.375}, {0.216506, 0.375}, {-0.433013, 0.0},
    {0.433013, 0.0},
    {-0.144338, 0.25}, {0.144338, -0.25}, {-0.144338, -0.25}, {0.144338, 0.25}, {-0.288675, 0.0}, {0.288675, 0.0},
    {-0.072169, 0.125}, {0.072169, -0.125}, {-0.072169, -0.125}, {0.072169, 0.125}, {-0.144338, 0.0}, {0.144338, 0.0},
    {-0.360844, 0.125}, {-0.360844, -0.125}, {0.360844, 0.125}, {0.360844, -0.125},
    {-0.288675, 0.25}, {-0.288675, -0.25}, {0.288675, 0.25}, {0.288675, -0.25},
    {-0.072169, 0.375}, {-0.072169, -0.375}, {0.072169, 0.375}, {0.072169, -0.375},
    {-0.216506, 0.125}, {-0.216506, -0.125}, {0.216506, 0.125}, {0.216506, -0.125},
    {0.0, 0.25}, {0.0, -0.25},
}};
constexpr int kHexRounds37[] = {7, 6, 6, 4, 4, 4, 4, 2, 0};
constexpr double kHexJitter37 = 0.0721688;

struct StandardGrid {
    std::span<const glm::dvec2> points;
    const int* rounds;  // none: rounds of 4
    double jitter;      // 0: the count's own
};
// Largest first; the square grid serves any count below 7 (its first points, below 4).
const StandardGrid kStandardGrids[] = {
    {kHexGrid37, kHexRounds37, kHexJitter37},
    {kHexGrid19, kHexRounds19, kHexJitter19},
    {kHexGrid7, kHexRounds7, kHexJitter7},
    {kSquareGrid, nullptr, 0.0},
};

constexpr int kSubPixelGrid = 16;  // a ray's place in its pixel: one of 16 x 16 cells, jittered within

// The radical inverse of n in `base`: the Halton sequence's nth value, n from 1.
double halton(std::size_t n, unsigned base) {
    double value = 0.0, digitWeight = 1.0 / base;
    for (; n > 0; n /= base, digitWeight /= base) value += double(n % base) * digitWeight;
    return value;
}

// The ith point (from 0) of POV-Ray's sub-random sequence over the disc of radius 0.5: Halton bases
// 2 (the squared radius) and 3 (the angle).
glm::dvec2 discPoint(std::size_t i) {
    const double radius = std::sqrt(halton(i + 1, 2) * 0.25);
    const double angle = halton(i + 1, 3) * 2.0 * std::numbers::pi;
    return {radius * std::cos(angle), radius * std::sin(angle)};
}

// The lens points beyond a standard grid's: from the disc sequence, each in a cell of a square grid
// of odd size over the lens that no point holds yet, as long as enough of the sequence is left.
void addDiscPoints(std::vector<glm::dvec2>& points, std::size_t gridPoints, int total) {
    const int size = 2 * int(std::ceil(std::sqrt(total / std::numbers::pi))) + 1;
    std::vector<int> taken(std::size_t(size) * size, 0);
    auto cell = [&](const glm::dvec2& p) -> int& {
        const int x = std::min(int((p.x + 0.5) * size), size - 1), y = std::min(int((p.y + 0.5) * size), size - 1);
        return taken[std::size_t(y) * size + x];
    };
    for (std::size_t i = 0; i < gridPoints; ++i) ++cell(points[i]);
    std::size_t next = 0;
    std::size_t remaining = std::size_t(total) * 10;
    for (int i = int(gridPoints); i < total; ++i) {
        glm::dvec2 p = discPoint(next++);
        --remaining;
        while ((cell(p) || glm::dot(p, p) > 0.25) && remaining > std::size_t(total - i)) {
            p = discPoint(next++);
            --remaining;
        }
        points.push_back(p);
        ++cell(p);
    }
}

int pseudoRandom(int v) { return povrayHashTable()[std::size_t(v & 0xfff)]; }

}  // namespace

bool FocalBlurLens::enabled(const Camera& camera) {
    return camera.blur.aperture != 0.0 && camera.blur.maxSamples > 0 && camera.projection != Projection::MeshCamera;
}

FocalBlurLens::FocalBlurLens(const Camera& camera) {
    const FocalBlur& blur = camera.blur;
    maxSamples_ = blur.maxSamples;
    minSamples_ = blur.minSamples;
    // Confidence thresholds: the variance allowed after n rays grows with chi-square's quantile for
    // n degrees of freedom, scaled so that it is `variance` at the full count.
    thresholds_.assign(std::size_t(maxSamples_), 0.0);
    if (maxSamples_ > 1) {
        const double scale = blur.variance / chiSquareUpperQuantile(maxSamples_ - 1, blur.confidence);
        for (int i = 0; i < maxSamples_; ++i)
            thresholds_[std::size_t(i)] = scale * chiSquareUpperQuantile(i + 1, blur.confidence);
    }
    // The largest standard grid that fits the count, topped up from the disc sequence; its own
    // jitter where the count is the grid's, else what spreads the count's points over the lens.
    const StandardGrid* chosen = &kStandardGrids[std::size(kStandardGrids) - 1];
    for (const StandardGrid& candidate : kStandardGrids) {
        if (int(candidate.points.size()) > maxSamples_) continue;
        chosen = &candidate;
        break;
    }
    const StandardGrid& grid = *chosen;
    roundSizes_ = grid.rounds;
    maxJitter_ = int(grid.points.size()) == maxSamples_ && grid.jitter > 0.0 ? grid.jitter
                                                                           : 0.5 / std::sqrt(double(maxSamples_));
    const std::size_t fromGrid = std::min(grid.points.size(), std::size_t(maxSamples_));
    lensPoints_.assign(grid.points.begin(), grid.points.begin() + std::ptrdiff_t(fromGrid));
    if (maxSamples_ > int(grid.points.size())) addDiscPoints(lensPoints_, grid.points.size(), maxSamples_);

    radius_ = blur.aperture * 0.5;
    location_ = camera.location;
    across_ = glm::normalize(glm::cross(camera.up, camera.direction));
    down_ = glm::normalize(glm::cross(camera.direction, across_));
    focalScale_ = blur.focalDistance / glm::length(camera.direction);
}

Ray FocalBlurLens::deflect(const Ray& ray, double x, double y, int sample) const {
    const glm::dvec2 jitter = jitter2d(x, y) * (maxJitter_ * 2.0);
    const glm::dvec2 onLens = radius_ * (lensPoints_[std::size_t(sample)] + jitter);
    const glm::dvec3 shift = across_ * onLens.x - down_ * onLens.y;
    // POV-Ray starts every blurred ray at the camera's location, whatever the projection.
    return {location_ + shift, glm::normalize(ray.direction * focalScale_ - shift)};
}

glm::dvec2 FocalBlurLens::subPixelOffset(double x, double y, int sample) const {
    const int seed = int(x * 313.0 + 11.0) + int(y * 311.0 + 17.0);
    const int cellX = pseudoRandom(seed + sample) % kSubPixelGrid, cellY = pseudoRandom(seed + sample + 1) % kSubPixelGrid;
    glm::dvec2 offset((2 * cellX + 1) / double(2 * kSubPixelGrid) - 0.5, (2 * cellY + 1) / double(2 * kSubPixelGrid) - 0.5);
    // POV-Ray moves the cell's centre by the jitter table's value less a half: the table's values
    // lie in [-0.5, 0.5] already, so the centre moves back by up to a whole cell.
    const glm::dvec2 jitter = jitter2d(offset.x, offset.y);
    return offset + (jitter - 0.5) / double(kSubPixelGrid);
}

glm::dvec4 FocalBlurLens::pixel(double x, double y, const TraceSample& trace) const {
    glm::dvec4 sum(0.0), sampleSum(0.0), squareSum(0.0);
    int n = 0, round = 0;
    do {
        int roundSize = 4;
        if (roundSizes_ && roundSizes_[round] > 0) roundSize = roundSizes_[round++];
        for (int i = 0; i < roundSize && n < maxSamples_; ++i, ++n) {
            const glm::dvec2 offset = subPixelOffset(x, y, n);
            // A ray the projection cannot make counts as transparent black in the variance only.
            glm::dvec4 c(0.0, 0.0, 0.0, 1.0);
            if (const std::optional<glm::dvec4> traced = trace(x + offset.x, y + offset.y, n)) {
                c = *traced;
                sum += c;
            }
            sampleSum += c;
            squareSum += c * c;
        }
        const glm::dvec4 mean = sampleSum / double(n);
        const glm::dvec4 varianceOfMean = (squareSum / double(n) - mean * mean) / double(n);
        if (n >= minSamples_ && glm::all(glm::lessThan(glm::abs(varianceOfMean), glm::dvec4(threshold(n))))) break;
    } while (n < maxSamples_);
    return sum / double(n);
}

}  // namespace povtrace
