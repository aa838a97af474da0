// tiling N: POV-Ray 3.7's 27 tilings of the x-z plane. Each gives a value that is 1 at the tiles'
// edges and falls toward their centres; tilings with several kinds of tile give each kind its own
// share of [0, 1] (two kinds: [0, 1/2] and [1/2, 1]), so that a colour map can tell them apart.
//
// The arithmetic is POV-Ray's, step for step: most tilings fold the point into one small cell by
// their symmetries, then measure distances to the cell's edges.

#include "texture/pattern_functions.h"
#include "texture/tiling_constants.h"

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

using namespace tiling;

// 1: squares.
double squares(double x, double z) {
    x = std::fabs(x);
    x -= std::floor(x);
    x = 2 * std::fabs(x - 0.5);
    z = std::fabs(z);
    z -= std::floor(z);
    z = 2 * std::fabs(z - 0.5);
    return std::max(x, z);
}

// 2: hexagons.
double hexagons(double x, double z) {
    x += 0.5;
    x -= 3.0 * std::floor(x / 3.0);
    z -= kSqrt3 * std::floor(z / kSqrt3);
    if (z > kHalfSqrt3) z = kSqrt3 - z;
    if (x > 1.5) {
        x -= 1.5;
        z = kHalfSqrt3 - z;
    }
    if ((kSqrt3 * x + z) < kHalfSqrt3) {
        x = 0.5 - x;
        z = kHalfSqrt3 - z;
    }
    if (x > 1.0) x = 2.0 - x;
    const double toEdge1 = 1.0 - (z / kHalfSqrt3);
    const double toEdge2 = 1.0 - (((kSqrt3 * x + z - kHalfSqrt3)) / kSqrt3);
    return std::max(0.0, std::min(1.0, std::max(toEdge1, toEdge2)));
}

// 3: triangles, pointing up and down.
double triangles(double x, double z) {
    int kind = 0;
    x -= std::floor(x);
    z -= kSqrt3 * std::floor(z / kSqrt3);
    if (z > kHalfSqrt3) {
        z = kSqrt3 - z;
        kind = 1 - kind;
    }
    if (x > 0.5) x = 1.0 - x;
    if (x != 0.0) {
        if (z / x > kSqrt3) {
            z = kHalfSqrt3 - z;
            x = 0.5 - x;
            kind = 1 - kind;
        }
    } else {
        z = kHalfSqrt3 - z;
        x = 0.5;
    }
    const double d1 = 1.0 - (z * 2 * kSqrt3);
    const double d2 = 1.0 - ((kSqrt3 * x - z) * kSqrt3);
    return kind / 2.0 + (0.5) * std::max(d1, d2);
}

// The lozenge measure shared by tilings 4 and 5, on a point already folded into [0, 1.5) x [0, sqrt3/2).
double lozengeCell(double x, double z) {
    if ((2.0 * z) > kHalfSqrt3) {
        z = kHalfSqrt3 - z;
        x = 1.5 - x;
    }
    if (x > 0.75) x -= 1.0;
    if (x != 0.0 && z / x > kSqrt3) {
        z = kHalfSqrt3 - z;
        x = 0.5 - x;
    }
    const double d1 = 1.0 - (z * 4.0 * kSqrt3 / 3.0);
    const double d2 = 1.0 - (std::fabs(kSqrt3 * x - z) * kSqrt3 * 2.0 / 3.0);
    return std::max(d1, d2);
}

// 4: lozenges.
double lozenges(double x, double z) {
    x -= std::floor(x);
    z -= kSqrt3 * std::floor(z / kSqrt3);
    if (z > kHalfSqrt3) {
        z -= kHalfSqrt3;
        x += 0.5;
    }
    return lozengeCell(x, z);
}

// 5: rhombuses in three orientations, a third of [0, 1] each.
double rhombuses(double x, double z) {
    int kind = 0;
    x += 0.5;
    x -= 3.0 * std::floor(x / 3.0);
    z -= kSqrt3 * std::floor(z / kSqrt3);
    if (z > kHalfSqrt3) {
        z = kSqrt3 - z;
        kind = 2 - kind;
    }
    if (x > 1.5) {
        x -= 1.5;
        z = kHalfSqrt3 - z;
        kind = 2 - kind;
    }
    if (x < 0.5) {
        x = 1.0 - x;
        kind = 2 - kind;
    }
    x -= 0.5;
    if (x == 0.0 || z / x > kSqrt3) {
        // The upright rhombus turned onto the one to its right.
        const double turnedX = (x / 2.0) + (z * kHalfSqrt3);
        const double turnedZ = (z / 2.0) - (x * kHalfSqrt3);
        z = turnedZ;
        x = turnedX;
        kind = 1;
    }
    double answer = lozengeCell(x, z);
    answer /= 3.0;
    answer += kind / 3.0;
    return std::max(0.0, std::min(1.0, answer));
}

// The distance measure of a rectangle tiling's cell: along x for a horizontal brick (kind 1), along z
// for a vertical one (kind 0), from a point moved to the brick's corner.
double brickCell(double x, double z, double kind) {
    if (kind == 1.0) {
        x = 2 * std::fabs(x - 0.5);
        z = 2 * (std::max(std::fabs(z), 0.5) - 0.5);
    } else {
        x = 2 * (std::max(std::fabs(x), 0.5) - 0.5);
        z = 2 * std::fabs(z - 0.5);
    }
    return std::max(x, z);
}

// 6: rectangles, horizontal and vertical, in a 4 x 4 block.
double rectangles(double x, double z) {
    x -= 4.0 * std::floor(x / 4.0);
    z -= 4.0 * std::floor(z / 4.0);
    double kind = 1.0;
    switch (int(x) + int(z) * 4) {
    case 0: case 4: z -= 1.0; break;
    case 1: case 2: x -= 2.0; kind = 0.0; break;
    case 3: x -= 3.0; break;
    case 5: case 9: x -= 1.0; z -= 2.0; break;
    case 6: case 7: x -= 3.0; z -= 1.0; kind = 0.0; break;
    case 8: z -= 2.0; kind = 0.0; break;
    case 10: case 14: x -= 2.0; z -= 3.0; break;
    case 11: x -= 4.0; z -= 2.0; kind = 0.0; break;
    case 12: case 13: x -= 1.0; z -= 3.0; kind = 0.0; break;
    case 15: x -= 3.0; z -= 4.0; break;
    }
    return std::fabs(brickCell(x, z, kind) / 2.0 + kind / 2);
}

// 7: octagons and squares.
double octagonsSquares(double x, double z) {
    z -= (kSqrt2 + 1.0) * std::floor(z / (kSqrt2 + 1.0));
    z -= kHalfSqrt2 + 0.5;
    z = std::fabs(z);
    x -= (kSqrt2 + 1.0) * std::floor(x / (kSqrt2 + 1.0));
    x -= kHalfSqrt2 + 0.5;
    x = std::fabs(x);
    if (z > x) std::swap(x, z);
    if ((x + z) < kHalfSqrt2) return (x + z) / kSqrt2;  // the square
    const double d1 = 1.0 - z;
    const double d2 = (kSqrt2 + kHalfSqrt2 - (x + z)) / kSqrt2;
    return std::max(0.500000000001, std::max(d1, d2));
}

// 8: squares and triangles in rows.
double squaresTriangles(double x, double z) {
    int kind = 0;
    x -= std::floor(x);
    z -= (2.0 + kSqrt3) * std::floor(z / (kSqrt3 + 2.0));
    if (z > kHalfSqrt3 + 1.0) {
        z -= kHalfSqrt3 + 1.0;
        x += (x > 0.5) ? -0.5 : 0.5;
    }
    if (x > 0.5) x = 1.0 - x;
    z -= 1.0;
    if (z > 0.0) {  // a triangle
        if (x != 0.0) {
            if (z / x > kSqrt3) {
                z = kHalfSqrt3 - z;
                x = 0.5 - x;
                kind = 1 - kind;
            }
        } else {
            z = kHalfSqrt3 - z;
            x = 0.5;
            kind = 1 - kind;
        }
        const double d1 = 1.0 - (2 * z * kSqrt3);
        const double d2 = 1.0 - ((kSqrt3 * x - z) * kSqrt3);
        return (kind + std::max(d1, d2)) / 3.0;
    }
    // a square
    if (z < -0.5) z = -1.0 - z;
    if (x > 0.5) x = 1.0 - x;
    const double d1 = std::min(2 + 2 * kSqrt3 * std::fabs(x), 3.0);
    const double d2 = std::min(2 + 2 * kSqrt3 * std::fabs(z), 3.0);
    return (5.0000001 - std::min(d1, d2)) / 3.0;
}

// 9: hexagons and triangles.
double hexagonsTriangles(double x, double z) {
    int kind = 0;
    x += 0.5;
    x -= 2.0 * std::floor(x / 2.0);
    z -= 2.0 * kSqrt3 * std::floor(z / (kSqrt3 * 2.0));
    if (z > kSqrt3) {
        z -= kSqrt3;
        x += (x < 1.0) ? 1.0 : -1.0;
    }
    if (z > kHalfSqrt3) {
        z = kSqrt3 - z;
        kind = 1 - kind;
    }
    if (x > 1.0) x = 2.0 - x;
    if ((kSqrt3 * x + z) < kHalfSqrt3) {  // a triangle
        const double d1 = 1.0 - (z * 2 * kSqrt3);
        const double d2 = 1.0 + ((kSqrt3 * x + z) - kHalfSqrt3) * kSqrt3;
        return (kind + std::max(d1, d2)) / 3.0;
    }
    const double d1 = 2 + 2 * (z * kSqrt3);
    const double d2 = 2 + 2 * ((kSqrt3 * x + z - kHalfSqrt3)) * kHalfSqrt3;
    return std::max(5.0 - std::min(d1, d2), 2.0000001) / 3.0;
}

// 10: squares, each row shifted by half a square.
double squaresOffset(double x, double z) {
    z -= 2.0 * std::floor(z / 2.0);
    if (z > 1.0) {
        x += 0.5;
        z -= 1.0;
    }
    x -= std::floor(x);
    x = 2 * std::fabs(x - 0.5);
    z = 2 * std::fabs(z - 0.5);
    return std::max(x, z);
}

// The 3 x 3 cell of tilings 11 and 12: a square in the middle, 2 x 1 rectangles around it.
double squareRectangleCell(double x, double z) {
    double kind = 2.0;
    switch (int(x) + int(z) * 3) {
    case 0: case 3: z -= 1.0; break;
    case 1: case 2: x -= 2.0; kind = 1.0; break;
    case 4: x -= 1.0; z -= 1.0; kind = 0.0; break;
    case 5: case 8: x -= 2.0; z -= 2.0; break;
    case 6: case 7: x -= 1.0; z -= 2.0; kind = 1.0; break;
    }
    if (kind == 1.0) {
        x = std::fabs(x);
        x = 2.0 * (std::max(x, 0.5) - 0.5);
        z = 2.0 * std::fabs(z - 0.5);
    }
    if (kind == 2.0) {
        x = 2.0 * std::fabs(x - 0.5);
        z = std::fabs(z);
        z = 2.0 * (std::max(z, 0.5) - 0.5);
    }
    if (kind == 0.0) {
        x = 2.0 * std::fabs(x - 0.5);
        z = 2.0 * std::fabs(z - 0.5);
    }
    return ((std::max(x, z)) + kind) / 3.0;
}

// 11: a square with rectangles turning round it.
double squareRectangles(double x, double z) {
    x -= 3.0 * std::floor(x / 3.0);
    z -= 3.0 * std::floor(z / 3.0);
    return squareRectangleCell(x, z);
}

// 12: the same, the rectangles turning both ways.
double rectanglesSquare(double x, double z) {
    x -= 6.0 * std::floor(x / 6.0);
    x -= 3.0;
    x = std::fabs(x);
    z -= 6.0 * std::floor(z / 6.0);
    z -= 3.0;
    z = std::fabs(z);
    return squareRectangleCell(x, z);
}

// 13: squares with a square inside, turned.
double squaresInternal(double x, double z) {
    x *= kSqrt2;
    x -= 4.0 * std::floor(x / 4.0);
    x -= 2.0;
    x = std::fabs(x);
    z *= kSqrt2;
    z -= 4.0 * std::floor(z / 4.0);
    z -= 2.0;
    z = std::fabs(z);
    double answer = 0;
    switch (int(x) + int(z) * 2) {
    case 0:
        x = std::max(x - 0.5, 0.0) * 2.0;
        z = std::max(z - 0.5, 0.0) * 2.0;
        answer = std::max(x, z) / 3.0;
        break;
    case 1:
        answer = (2.0 + std::fabs(1.5 - x) * 2.0) / 3.0;
        if (z > 0.5) answer = std::max(answer, (3.0 - kSqrt2 * std::fabs(x - z)) / 3.0);
        break;
    case 2:
        answer = (1.0 + std::fabs(1.5 - z) * 2.0) / 3.0;
        if (x > 0.5) answer = std::max(answer, (2.0 - kSqrt2 * std::fabs(x - z)) / 3.0);
        break;
    case 3:
        if (x > z) answer = std::max((2.0 + std::fabs(1.5 - x) * 2.0) / 3.0, (3.0 - kSqrt2 * std::fabs(z - x)) / 3.0);
        else answer = std::max((1.0 + std::fabs(1.5 - z) * 2.0) / 3.0, (2.0 - kSqrt2 * std::fabs(x - z)) / 3.0);
        break;
    }
    return answer;
}

// 14: the same with five kinds of tile, by orientation.
double squaresInternal5(double x, double z) {
    x *= kSqrt2;
    x -= 4.0 * std::floor(x / 4.0);
    x -= 2.0;
    const int mirrorX = (x < 0) ? 1 : 0;
    x = std::fabs(x);
    z *= kSqrt2;
    z -= 4.0 * std::floor(z / 4.0);
    z -= 2.0;
    const int mirrorZ = (z < 0) ? 2 : 3;
    z = std::fabs(z);
    double answer = 0;
    switch (int(x) + int(z) * 2) {
    case 0:
        x = std::max(x - 0.5, 0.0) * 2.0;
        z = std::max(z - 0.5, 0.0) * 2.0;
        answer = (4.000001 + std::max(x, z)) / 5.0;
        break;
    case 1:
        answer = std::fabs(1.5 - x) * 2.0;
        if (z > 0.5) answer = std::max(answer, 1.0 - kSqrt2 * std::fabs(x - z));
        answer += mirrorX;
        answer /= 5.0;
        break;
    case 2:
        answer = std::fabs(1.5 - z) * 2.0;
        if (x > 0.5) answer = std::max(answer, 1.0 - kSqrt2 * std::fabs(x - z));
        answer += mirrorZ;
        answer /= 5.0;
        break;
    case 3:
        if (x > z) answer = std::max(std::fabs(1.5 - x) * 2.0, 1.0 - kSqrt2 * std::fabs(z - x)) + mirrorX;
        else answer = std::max(std::fabs(1.5 - z) * 2.0, 1.0 - kSqrt2 * std::fabs(x - z)) + mirrorZ;
        answer /= 5.0;
        break;
    }
    return answer;
}

// 15: 1 x 1 and 2 x 2 squares in a 5 x 5 block.
double squaresDouble(double x, double z) {
    x -= 5.0 * std::floor(x / 5.0);
    z -= 5.0 * std::floor(z / 5.0);
    double kind = 0.50000001;
    switch (int(x) + int(z) * 5) {
    case 0: kind = 0.0; break;
    case 1: case 2: x -= 2.0; break;
    case 3: case 4: case 8: case 9: x -= 4.0; z -= 1.0; break;
    case 5: case 6: case 10: case 11: z -= 2.0; x -= 1.0; break;
    case 7: kind = 0.0; x -= 2.0; z -= 1.0; break;
    case 12: case 13: case 17: case 18: x -= 3.0; z -= 3.0; break;
    case 14: x -= 4.0; z -= 2.0; kind = 0.0; break;
    case 15: case 20: z -= 4.0; break;
    case 16: x -= 1.0; z -= 3.0; kind = 0.0; break;
    case 21: case 22: x -= 2.0; z -= 5.0; break;
    case 23: x -= 3.0; z -= 4.0; kind = 0.0; break;
    case 24: case 19: x -= 5.0; z -= 4.0; break;
    }
    if (kind != 0.0) {
        x = 2 * (std::max(std::fabs(x), 0.5) - 0.5);
        z = 2 * (std::max(std::fabs(z), 0.5) - 0.5);
    } else {
        x = 2 * std::fabs(x - 0.5);
        z = 2 * std::fabs(z - 0.5);
    }
    return std::fabs((std::max(x, z)) / 2.0 + kind);
}

// The shared start of tilings 16 and 17 (hexagon, squares, triangles): the point folded into
// [0, 1 + sqrt3/2]^2, with the mirrors and the turn it took counted.
struct HexaSquareTriangleCell {
    double x, z;
    int mirrorX = 0, mirrorZ = 0, turned = 0;
};
HexaSquareTriangleCell foldHexaSquareTriangle(double x, double z) {
    HexaSquareTriangleCell c{x, z};
    c.x += 0.5;
    c.x -= (3.0 + kSqrt3) * std::floor(c.x / (3.0 + kSqrt3));
    c.z -= 2.0 * (1.0 + kSqrt3) * std::floor(c.z / ((kSqrt3 + 1.0) * 2.0));
    if (c.x > (kHalfSqrt3 + 1.5)) {
        c.x -= (kHalfSqrt3 + 1.5);
        c.z += (c.z < kSqrt3 + 1.0) ? (kHalfSqrt3 + 0.5) : (-1 * (kHalfSqrt3 + 0.5));
    }
    if (c.z > (kSqrt3 + 1.0)) c.z -= kSqrt3 + 1.0;
    if (c.z > (0.5 + kHalfSqrt3)) {
        c.z = kSqrt3 + 1.0 - c.z;
        c.mirrorZ = 1 - c.mirrorZ;
    }
    if (c.x > (1.0 + kHalfSqrt3)) {
        c.x = kSqrt3 + 2.0 - c.x;
        c.mirrorX = 1 - c.mirrorX;
    }
    if (((kSqrt3 * c.x + c.z) < (kHalfSqrt3 + 2.0)) && (c.x < 0.5 + kHalfSqrt3)) {
        // A triangle or square: turned into the lower part.
        c.z -= 0.5 + kHalfSqrt3;
        c.x -= 1.0 + kHalfSqrt3;
        const double turnedX = (c.x / 2.0) - (c.z * kHalfSqrt3);
        const double turnedZ = (c.z / 2.0) + (c.x * kHalfSqrt3);
        c.z = turnedZ;
        c.x = turnedX;
        c.z += 0.5 + kHalfSqrt3;
        c.x += 1.0 + kHalfSqrt3;
        c.turned = 1 - c.turned;
        if (c.z < 0) c.z *= -1;
        if (c.x > (1.0 + kHalfSqrt3)) {
            c.x = kSqrt3 + 2.0 - c.x;
            c.mirrorX = 1 - c.mirrorX;
            c.mirrorZ = 1 - c.mirrorZ;
        }
    }
    return c;
}

bool inHexagon(const HexaSquareTriangleCell& c) { return !((kSqrt3 * c.x + c.z) < (kHalfSqrt3 + 2.0)) && !(c.z < 0.5); }

double hexagonEdge(double x, double z) {
    z = std::fabs(z - 0.5);
    x = std::fabs(x - kHalfSqrt3);
    return std::min(2 * z * kSqrt3, ((kSqrt3 * x + z)) * kSqrt3 - 1.5);
}

// 16: a hexagon, squares and triangles.
double hexagonSquaresTriangles(double x, double z) {
    const HexaSquareTriangleCell c = foldHexaSquareTriangle(x, z);
    if (inHexagon(c)) return std::max(3.0 - hexagonEdge(c.x, c.z), 2.0000001) / 3.0;
    if (!(c.z < 0.5)) return 0.0;
    if (c.x > kHalfSqrt3 + 0.5) {  // a square
        const double sx = c.x - (kHalfSqrt3 + 0.5), sz = c.z - 0.5;
        const double d1 = std::max(1.0 + sz * 2 * kSqrt3, 0.0);
        const double d2 = std::max(1.0 - sx * 2 * kSqrt3, 0.0);
        return std::max(d1, d2) / 3.0;
    }
    const double tx = std::fabs(c.x - (kHalfSqrt3 + 0.5));  // a triangle
    const double d2 = ((kSqrt3 * c.z + tx)) * kSqrt3 + 0.5;
    const double d1 = 2.0 - (tx * 2.0 * kSqrt3);
    return (std::max(d1, d2)) / 3.0;
}

// 17: the same, each tile by its orientation: a hexagon, three squares, two triangles.
double hexagonSquaresTriangles6(double x, double z) {
    const HexaSquareTriangleCell c = foldHexaSquareTriangle(x, z);
    if (inHexagon(c)) return std::max(6.0 - hexagonEdge(c.x, c.z), 5.000001) / 6.0;
    if (!(c.z < 0.5)) return 0.0;
    if (c.x > kHalfSqrt3 + 0.5) {  // a square
        const double sx = c.x - (kHalfSqrt3 + 0.5), sz = c.z - 0.5;
        const double d1 = std::max(1.0 + sz * 2 * kSqrt3, 0.0);
        const double d2 = std::max(1.0 - sx * 2 * kSqrt3, 0.0);
        return (std::max(d1, d2) + c.turned * (1.000001 + ((c.mirrorX + c.mirrorZ) % 2))) / 6.0;
    }
    const double tx = std::fabs(c.x - (kHalfSqrt3 + 0.5));  // a triangle
    const double d2 = ((kSqrt3 * c.z + tx)) * kSqrt3 + 0.5;
    const double d1 = 2.0 - (tx * 2.0 * kSqrt3);
    const double answer = std::max(d1, d2);
    return ((c.turned + c.mirrorX) % 2 ? 2.0 + answer : 3.0 + answer) / 6.0;
}

// 18: pairs of rectangles, horizontal and vertical, in a 4 x 4 block.
double rectanglePairs(double x, double z) {
    x -= 4.0 * std::floor(x / 4.0);
    z -= 4.0 * std::floor(z / 4.0);
    double kind = 1.0;
    switch (int(x) + int(z) * 4) {
    case 0: case 4: z -= 1.0; break;
    case 1: case 5: x -= 1.0; z -= 1.0; break;
    case 2: case 3: x -= 3.0; kind = 0.0; break;
    case 6: case 7: x -= 3.0; z -= 1.0; kind = 0.0; break;
    case 8: case 9: x -= 1.0; z -= 2.0; kind = 0.0; break;
    case 12: case 13: x -= 1.0; z -= 3.0; kind = 0.0; break;
    case 10: case 14: x -= 2.0; z -= 3.0; break;
    case 11: case 15: x -= 3.0; z -= 3.0; break;
    }
    return std::fabs((brickCell(x, z, kind) + kind) / 2.0);
}

// The triangle-or-hexagon measure of tilings 19 and 20, once the point is folded.
double hexaTriangleCell(double x, double z) {
    int kind = 0;
    int row = int(z / kHalfSqrt3);
    if (row == 2) {
        row = 1;
        z = 2 * kSqrt3 - z;
        kind = 1 - kind;
    }
    if ((!row) || (x > 2.0) || ((z + kSqrt3 * x < kSqrt3) || (kSqrt3 * x - z > kSqrt3))) {
        // a triangle
        x -= 1.0 * std::floor(x / 1.0);
        z -= kSqrt3 * std::floor(z / kSqrt3);
        if (z > kHalfSqrt3) {
            z = kSqrt3 - z;
            kind = 1 - kind;
        }
        if (x > 0.5) x = 1.0 - x;
        if (x != 0.0) {
            if (z / x > kSqrt3) {
                z = kHalfSqrt3 - z;
                x = 0.5 - x;
                kind = 1 - kind;
            }
        } else {
            z = kHalfSqrt3 - z;
            x = 0.5;
            kind = 1 - kind;
        }
        const double d1 = 1.0 - (z * 2 * kSqrt3);
        const double d2 = 1.0 - ((kSqrt3 * x - z) * kSqrt3);
        return (kind + std::max(d1, d2)) / 3.0;
    }
    // a hexagon
    z -= kHalfSqrt3;
    if (x > 1.0) x = 2.0 - x;
    const double d1 = 2 + 2 * (z * kSqrt3);
    const double d2 = 2 + 2 * ((kSqrt3 * x + z - kHalfSqrt3)) * kHalfSqrt3;
    return std::max(5.0 - std::min(d1, d2), 2.000001) / 3.0;
}

// Rows of tilings 19 and 20 are shifted by half a unit every three triangle heights.
int hexaTriangleRow(double z) {
    int row = int(z / kHalfSqrt3);
    row /= 3;
    if (z < 0) row -= 1;
    return row;
}

// 19: hexagons and triangles, right-handed.
double hexagonsTrianglesRight(double x, double z) {
    x += hexaTriangleRow(z) / 2.0;
    z -= 3 * kHalfSqrt3 * std::floor(z / (3 * kHalfSqrt3));
    x += 7.0;
    x -= 7.0 * std::floor(x / 7.0);
    if ((x > 4.5) && (z > kSqrt3)) {
        x -= 4.5;
        z -= kHalfSqrt3;
    }
    if ((x > 5.0) && (z < kHalfSqrt3)) {
        x -= 5;
        z += kSqrt3;
    }
    if ((x > 2.5) && (z < kSqrt3)) {
        x -= 2.5;
        z += kHalfSqrt3;
    }
    return hexaTriangleCell(x, z);
}

// 20: hexagons and triangles, left-handed.
double hexagonsTrianglesLeft(double x, double z) {
    x -= hexaTriangleRow(z) / 2.0;
    z -= 3 * kHalfSqrt3 * std::floor(z / (3 * kHalfSqrt3));
    x += 7.0;
    x -= 7.0 * std::floor(x / 7.0);
    if ((x > 2.0) && (z < kHalfSqrt3)) {
        x -= 2.0;
        z += kSqrt3;
    }
    if ((x > 4.5) && (z < kSqrt3)) {
        x -= 4.5;
        z += kHalfSqrt3;
    }
    if ((x > 2.5) && (z > kSqrt3)) {
        x -= 2.5;
        z -= kHalfSqrt3;
    }
    return hexaTriangleCell(x, z);
}

// 21: squares and triangles, six kinds by orientation.
double squaresTriangles6(double x, double z) {
    int kind = 0, orientation = 0, flipped = 0;
    x -= (1.0 + kSqrt3) * std::floor(x / (1.0 + kSqrt3));
    z -= (1.0 + kSqrt3) * std::floor(z / (1.0 + kSqrt3));
    if (z > 0.5 + kHalfSqrt3) {
        z = 1.0 + kSqrt3 - z;
        kind = 1 - kind;
    }
    if (x > 0.5 + kHalfSqrt3) {
        x = 1.0 + kSqrt3 - x;
        kind = 1 - kind;
        flipped = 1;
    }
    const int xFlop = (2.0 * x + (kSqrt3 - 1.0) * 2.0 * z / (kSqrt3 + 1.0) > (kSqrt3)) ? 1 : 0;
    const int zFlop = (2.0 * z * kSqrt3 + (kSqrt3 - 3.0) * 2.0 * x / (kSqrt3 + 1.0) > (kSqrt3)) ? 1 : 0;
    double t;
    switch (xFlop + 2 * zFlop) {
    case 0: orientation = 2 * flipped; break;
    case 1:  // turned clockwise
        orientation = flipped ? 1 + 2 * kind : 3 - 2 * kind;
        t = x;
        x = z;
        z = kHalfSqrt3 + 0.5 - t;
        break;
    case 2:  // turned counterclockwise
        orientation = flipped ? 3 - 2 * kind : 1 + 2 * kind;
        t = z;
        z = x;
        x = kHalfSqrt3 + 0.5 - t;
        break;
    case 3:  // mirrored
        orientation = flipped ? 0 : 2;
        x = kHalfSqrt3 + 0.5 - x;
        z = kHalfSqrt3 + 0.5 - z;
        break;
    }
    if (x == 0.0) {
        z = 0.0;
        x = 0.0;
    }
    double slope = (z * 2 * kSqrt3) - kSqrt3 + x * 2;
    if (slope < 0) {  // a triangle
        const double d1 = -1.5 / kSqrt3 * slope;
        const double d2 = 2.0 * x * kSqrt3;
        return (orientation + 1.0 - std::min(d1, d2)) / 6.0;
    }
    // a square
    slope *= 1.5 / kSqrt3;
    slope = std::min(slope, 1.0);
    if (kind) {
        slope *= -1;
        slope += 6.0;
        slope /= 6.0;
        slope = std::max(slope, 5.000001 / 6.0);
        return std::min(slope, 1.0);
    }
    slope *= -1;
    slope += 5.0;
    slope /= 6.0;
    slope = std::min(slope, 5.0 / 6.0);
    return std::max(slope, 4.000001 / 6.0);
}

// 22: dodecagons and triangles.
double dodecagonsTriangles(double x, double z) {
    int toggle = 0;  // switched each time a triangle is mirrored
    x -= (2.0 + kSqrt3) * std::floor(x / (2.0 + kSqrt3));
    z -= (3.0 + 2.0 * kSqrt3) * std::floor(z / (3.0 + 2.0 * kSqrt3));
    if (z > kSqrt3 + 1.5) {
        z -= kSqrt3 + 1.5;
        x += (x < (1.0 + kHalfSqrt3) ? 1.0 : -1.0) * (1.0 + kHalfSqrt3);
    }
    if (x > 1.0 + kHalfSqrt3) x = 2.0 + kSqrt3 - x;
    if (z > 1.0 + kHalfSqrt3) {
        z = 2.0 + kSqrt3 - z;
        toggle = 1 - toggle;
    }
    double d2 = x - kHalfSqrt3 - 0.5 + z * kSqrt3;
    if (d2 < 0.0) {
        const double tx = x, tz = z;
        x = (1.0 + kSqrt3) / 4.0 + 0.5 * tx - kHalfSqrt3 * tz;
        z = (3.0 + kSqrt3) / 4.0 - kHalfSqrt3 * tx - 0.5 * tz;
        d2 *= -1.0;
    }
    const double d1 = (z * 3.0);  // from the bottom line
    double d3 = z - kHalfSqrt3 - 0.5 + x * kSqrt3;
    d3 *= kSqrt3;
    d2 *= kSqrt3;
    const double d4 = (x * 3.0);  // from the vertical line
    if (d3 < 0.0) return (std::max(d3, -1.0) + 1 + toggle) / 3.0;
    double value = std::min(std::min(std::min(std::min(d1, d2), d3), d4), 1.0);
    return (3.0000001 - value) / 3.0;
}

// The dodecagon, hexagon and square measure of tilings 23 and 24; `squareBase` is what slanted squares
// start from (2 for tiling 23; 3, or 4 when mirrored an odd number of times, for tiling 24).
double dodecagonHexagonCell(double x, double z, double dodecagonTop, double squareBase) {
    double d2 = x - kHalfSqrt3 - 1.5 + z * kSqrt3;
    if (d2 < 0.0) {
        const double tx = x, tz = z;
        x = (3.0 + kSqrt3) / 4.0 + 0.5 * tx - kHalfSqrt3 * tz;
        z = (3.0 + 3.0 * kSqrt3) / 4.0 - kHalfSqrt3 * tx - 0.5 * tz;
    }
    d2 = x - kHalfSqrt3 - 2.5 + z * kSqrt3;
    double d1 = (z * 2.0) - kSqrt3;  // from the bottom line
    double d3 = z - 1.5 * kSqrt3 - 0.5 + x * kSqrt3;
    double d4 = ((x - 0.5) * 2.0);  // from the vertical line
    if (d2 >= 0.0 && d1 >= 0.0 && d3 >= 0.0 && d4 >= 0.0)  // the dodecagon
        return dodecagonTop - std::min(std::min(std::min(std::min(d1, d2), d3), d4), 1.0);
    double d5 = 2 * z - 2 * kSqrt3 - 1.0;
    if (d5 >= 0) return 2.0 - std::min(d5, -d4);
    double d6 = kSqrt3 * x - z - kHalfSqrt3 + 0.5;
    double d7 = d6 - 2.0;
    switch ((d6 >= 0 ? 0 : 1) + (d7 >= 0.0 ? 2 : 0)) {
    case 1:  // the left hexagon
        return 1.0 - std::min(std::min(std::min(-d6, -d3), -d5), 1.0);
    case 2:  // the bottom hexagon
        return 1.0 - std::min(std::min(d7, -d1), 1.0);
    default:  // a slanted square
        return squareBase - std::min(std::min(d6, -d2), -d7);
    }
}

struct DodecagonHexagonFold {
    double x, z;
    int mirrors;
};
DodecagonHexagonFold foldDodecagonHexagon(double x, double z) {
    int mirrors = 0;
    x -= (3.0 + kSqrt3) * std::floor(x / (3.0 + kSqrt3));
    z -= (3.0 + 3.0 * kSqrt3) * std::floor(z / (3.0 + 3.0 * kSqrt3));
    if (z > 1.5 * kSqrt3 + 1.5) {
        z -= 1.5 * kSqrt3 + 1.5;
        x += (x < (1.5 + kHalfSqrt3) ? 1.0 : -1.0) * (1.5 + kHalfSqrt3);
    }
    if (x > 1.5 + kHalfSqrt3) {
        x = 3.0 + kSqrt3 - x;
        ++mirrors;
    }
    if (z > 1.0 + kSqrt3) {
        z = 2.0 + 2.0 * kSqrt3 - z;
        ++mirrors;
    }
    return {x, z, mirrors};
}

// 23: dodecagons, hexagons and squares.
double dodecagonsHexagons(double x, double z) {
    const DodecagonHexagonFold f = foldDodecagonHexagon(x, z);
    return dodecagonHexagonCell(f.x, f.z, 3.000001, 2.0) / 3.0;
}

// 24: the same, the squares in two kinds by orientation.
double dodecagonsHexagons5(double x, double z) {
    const DodecagonHexagonFold f = foldDodecagonHexagon(x, z);
    return dodecagonHexagonCell(f.x, f.z, 5.000001, (f.mirrors % 2) + 3.0) / 5.0;
}

}  // namespace

double penroseTiling(int number, double x, double z);  // penrose_tiling.cpp

double tilingPattern(const Pattern& pattern, const glm::dvec3& p, const PatternLookup&) {
    using Tiling = double (*)(double, double);
    static constexpr Tiling tilings[] = {
        squares, hexagons, triangles, lozenges, rhombuses, rectangles, octagonsSquares, squaresTriangles,
        hexagonsTriangles, squaresOffset, squareRectangles, rectanglesSquare, squaresInternal, squaresInternal5,
        squaresDouble, hexagonSquaresTriangles, hexagonSquaresTriangles6, rectanglePairs, hexagonsTrianglesRight,
        hexagonsTrianglesLeft, squaresTriangles6, dodecagonsTriangles, dodecagonsHexagons, dodecagonsHexagons5};
    const int number = pattern.parameters->tilingNumber;
    if (number >= 25 && number <= 27) return penroseTiling(number, p.x, p.z);
    if (number < 1 || number > 24) return squares(p.x, p.z);
    return tilings[number - 1](p.x, p.z);
}

}  // namespace povtrace
