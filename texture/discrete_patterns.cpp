// The tilings whose values are indices into a list of colours (pigments, normals, textures): checker,
// brick, hexagon, square, triangular and cubic, as POV-Ray 3.7 computes them.

#include "texture/pattern_functions.h"

#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON: points on the edge between two tiles go to the tile above.
constexpr double kEpsilon = 1e-10;
constexpr double kSqrt3 = 1.7320508075688772935274463415059;
constexpr double kHalfSqrt3 = 0.86602540378443864676372317075294;

// The fraction of x in [0, 1), as POV-Ray's brick takes it: truncated, then lifted when negative.
double brickFraction(double x) {
    double f = x - double(int(x));
    if (f < 0.0) f += 1.0;
    return f;
}

}  // namespace

double checkerPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) {
    const int sum = int(std::floor(p.x + kEpsilon) + std::floor(p.y + kEpsilon) + std::floor(p.z + kEpsilon));
    return (sum & 1) ? 1.0 : 0.0;
}

// 0 in the mortar, 1 in a brick. Courses alternate, each offset by half a brick.
double brickPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    const BrickParameters& parameters = pattern.parameters->brick;
    const double mortar = parameters.mortar - 2.0 * kEpsilon;
    const double fudge = kEpsilon + mortar;
    const glm::dvec3 q = p + fudge;
    const glm::dvec3& size = parameters.size;
    const glm::dvec3 mortarShare = mortar / size;

    if (brickFraction(q.y / size.y) <= mortarShare.y) return 0.0;  // between courses
    const bool evenCourse = brickFraction(q.y / size.y * 0.5) <= 0.5;
    const double offset = evenCourse ? 0.0 : 0.5;
    if (brickFraction(q.x / size.x + offset) <= mortarShare.x) return 0.0;        // brick ends
    if (brickFraction(q.z / size.z + (0.5 - offset)) <= mortarShare.z) return 0.0;  // across the wall
    return 1.0;
}

// 0, 1 or 2: three interlocking hexagon colours in the x-z plane.
double hexagonPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) {
    constexpr double xFactor = 0.5;          // each triangle split in half for the grid
    constexpr double zFactor = 0.866025404;  // sqrt(3)/2, as POV-Ray writes it
    const double x = std::fabs(p.x);
    // z < 0 is moved by the grid's height rather than mirrored.
    const double z = p.z < 0.0 ? 5.196152424 - std::fabs(p.z) : p.z;
    double xs = x / xFactor, zs = z / zFactor;
    xs -= std::floor(xs / 6.0) * 6.0;
    zs -= std::floor(zs / 6.0) * 6.0;
    const int xm = int(std::floor(xs)) % 6;
    const int zm = int(std::floor(zs)) % 6;
    // Blocks in columns 0, 5 and 2, 3 take one colour each; columns 1 and 4 are split diagonally.
    static constexpr int straight05[6] = {0, 1, 1, 2, 2, 0};
    static constexpr int straight23[6] = {2, 2, 0, 0, 1, 1};
    static constexpr int below[6] = {0, 2, 1, 0, 2, 1};
    static constexpr int above[6] = {2, 1, 0, 2, 1, 0};
    switch (xm) {
    case 0: case 5: return straight05[zm];
    case 2: case 3: return straight23[zm];
    default: {
        double xl = xs - xm;
        const double zl = zs - zm;
        if ((xm + zm) % 2 == 1) xl = 1.0 - xl;
        if (xl == 0.0) xl = 0.0001;
        return (zl / xl) < 1.0 ? below[zm] : above[zm];
    }
    }
}

// 0 to 3: four colours in unit squares of the x-z plane.
double squarePattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) {
    const int x = int(std::floor(p.x)), z = int(std::floor(p.z));
    static constexpr double colour[2][2] = {{0.0, 1.0}, {3.0, 2.0}};  // [x odd][z odd]
    return colour[x & 1][z & 1];
}

// 0 to 5: six colours of equilateral triangles around each vertex of a triangle grid in the x-z plane.
double triangularPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) {
    double xs = p.x - 3.0 * std::floor(p.x / 3.0);
    double zs = p.z - kSqrt3 * std::floor(p.z / kSqrt3);
    const int column = int(std::floor(xs));
    xs -= column;
    const bool upper = zs >= kHalfSqrt3;
    if (upper) zs = kSqrt3 - zs;  // mirrored into the lower half
    // Which of the triangles in this unit cell: by the slopes to its two lower corners.
    double answer = 1.0;
    const double k = 1.0 - xs;
    if (xs != 0.0 && k != 0.0) {
        const int side = (zs / xs < kSqrt3 ? 1 : 0) + (zs / k < kSqrt3 ? 2 : 0);
        static constexpr double bySide[4] = {0.0, 3.0, 1.0, 0.0};
        answer = bySide[side];
    }
    answer = (int(answer) & 1) ? std::fmod(answer + 2.0 * column, 6.0) : std::fmod(6.0 + answer - 2.0 * column, 6.0);
    return upper ? 5.0 - answer : answer;
}

// 0 to 5: the six pyramids around the axes, +x, +y, +z, -x, -y, -z.
double cubicPattern(const Pattern&, const glm::dvec3& p, const PatternLookup&) {
    const double ax = std::fabs(p.x), ay = std::fabs(p.y), az = std::fabs(p.z);
    if (p.x >= 0 && p.x >= ay && p.x >= az) return 0.0;
    if (p.y >= 0 && p.y >= ax && p.y >= az) return 1.0;
    if (p.z >= 0 && p.z >= ax && p.z >= ay) return 2.0;
    if (p.x < 0 && p.x <= -ay && p.x <= -az) return 3.0;
    if (p.y < 0 && p.y <= -ax && p.y <= -az) return 4.0;
    return 5.0;
}

}  // namespace povtrace
