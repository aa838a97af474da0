// tiling 25 to 27: POV-Ray 3.7's Penrose tilings, built by subdividing tiles about the origin until
// the point's tile is small enough: 25 the pentagon, star, boat and diamond tiling (P1), 26 kites and
// darts (P2), 27 rhombs (P3). The factors 5.55 and 4.46 that scale the distances to the tile edges
// are POV-Ray's own, found by trial.

#include "texture/tiling_constants.h"

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

using namespace tiling;

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

double max3(double a, double b, double c) { return std::max(std::max(a, b), c); }

// ---- Kites and darts (26), rhombs (27)

double halfDart(double x, double z, int depth, bool rhombs);

double halfKite(double x, double z, int depth, bool rhombs) {
    z = std::fabs(z);
    if (depth > 0) {
        if (z < (x - kInversePhi) * kTan144) return halfDart(x * kPhi, z * kPhi, depth - 1, rhombs);
        x -= kCos36;
        z -= kSin36;
        const double turnedX = x * kCos108 - z * kSin108;
        const double turnedZ = z * kCos108 + x * kSin108;
        return halfKite(turnedX * kPhi, turnedZ * kPhi, depth - 1, rhombs);
    }
    if (rhombs) {
        if (z < (x - kInversePhi) * kTan72) {
            const double d1 = std::fabs(kSin72 * (x - kInversePhi) - kCos72 * z) * 5.55;
            const double d2 = std::fabs(kSin108 * (x - 1) - kCos108 * z) * 5.55;
            return max3(1.0 - d1 / 2, 1.0 - d2 / 2, 0.5 + kTilingEpsilon);
        }
        const double d1 = std::fabs(z) * 5.55;
        const double d2 = std::fabs(kSin72 * (x - kInversePhi) - kCos72 * z) * 5.55;
        return std::min(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kTilingEpsilon);
    }
    const double d1 = std::fabs(kSin36 * x - kCos36 * z) * 4.46;
    const double d2 = std::fabs(kSin108 * (x - 1) - kCos108 * z) * 4.46;
    return std::min(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kTilingEpsilon);
}

double halfDart(double x, double z, int depth, bool rhombs) {
    z = std::fabs(z);
    if (depth > 0) {
        if (z < (x - kInversePhi) * kTan108) {
            const double turnedX = x * kCos36 + z * kSin36;
            const double turnedZ = z * kCos36 - x * kSin36;
            return halfKite(turnedX * kPhi, turnedZ * kPhi, depth - 1, rhombs);
        }
        x -= 1;
        const double turnedX = x * kCos144 + z * kSin144;
        const double turnedZ = z * kCos144 - x * kSin144;
        return halfDart(turnedX * kPhi, turnedZ * kPhi, depth - 1, rhombs);
    }
    if (rhombs) {
        const double d1 = std::fabs(kSin36 * x - kCos36 * z) * 5.55;
        const double d2 = std::fabs(kSin144 * (x - 1) - kCos144 * z) * 5.55;
        return std::min(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kTilingEpsilon);
    }
    const double d1 = std::fabs(z) * 4.46;
    const double d2 = std::fabs(kSin144 * (x - 1) - kCos144 * z) * 4.46;
    return max3(1.0 - d1 / 2, 1.0 - d2 / 2, 0.5 + kTilingEpsilon);
}

// Folds (x, z) into the 36-degree wedge about +x by the tiling's five-fold mirror symmetry.
void pentagonSymmetry(double& x, double& z, double r) {
    z = std::fabs(z);
    if (x < r * kCos36) {
        const bool far = x < r * kCos108;
        const double s = far ? kSin144 : kSin72, c = far ? kCos144 : kCos72;
        const double turnedX = x * c + z * s;
        const double turnedZ = z * c - x * s;
        x = turnedX;
        z = std::fabs(turnedZ);
    }
}

double kitesOrRhombs(double x, double z, bool rhombs) {
    const double r = std::sqrt(x * x + z * z);
    if (r <= kEpsilon) return 1.0;
    pentagonSymmetry(x, z, r);
    if (rhombs) {
        x *= kInversePhi;
        z *= kInversePhi;
    }
    const double distance = std::fabs(kSin108 * x - kCos108 * z) / kCos18;
    int depth = std::max(0, int(std::ceil(std::log(distance) / std::log(kPhiSquared))));
    x *= std::pow(kInversePhiSquared, depth);
    z *= std::pow(kInversePhiSquared, depth);
    if (depth % 2) {
        const double turnedX = x * kCos36 + z * kSin36;
        const double turnedZ = z * kCos36 - x * kSin36;
        x = turnedX;
        z = std::fabs(turnedZ);
    }
    depth *= 2;
    return halfKite(x, z, depth, rhombs);
}

// ---- Pentagons, stars, boats and diamonds (25); six kinds of tile, a sixth of [0, 1] each.

double pentagon1(double x, double z, int depth);
double pentagon2(double x, double z, int depth, bool insideQuad);
double pentagon3(double x, double z, int depth, bool insideWedge);
double star(double x, double z, int depth);
double boat(double x, double z, int depth, bool insideWedge);
double diamond(double x, double z, int depth, bool sideA);

void pentagonSymmetry(double& x, double& z) { pentagonSymmetry(x, z, std::sqrt(x * x + z * z)); }

double pentagonDistance(double x) { return std::fabs(x - 0.5 / kTan36) * 5.55 * kInversePhi; }

double pentagon1(double x, double z, int depth) {
    z = std::fabs(z);
    pentagonSymmetry(x, z);
    if (depth > 0) {
        if (z < (x - 0.5 / kTan36) * kTan54 + 0.5)
            return pentagon2((x - 0.5 / kTan36 - kInversePhi * 0.5 * kCos72 / kSin36) * kPhi, z * kPhi, depth - 1, false);
        const double turnedX = x * kCos36 + z * kSin36;
        const double turnedZ = z * kCos36 - x * kSin36;
        return star(turnedX * kPhi, turnedZ * kPhi, depth - 1);
    }
    return std::min(std::max(1.0 / 6 - pentagonDistance(x) / 6, 0.0), 1.0 / 6 - kTilingEpsilon);
}

double pentagon2(double x, double z, int depth, bool insideQuad) {
    z = std::fabs(z);
    if (depth > 0) {
        if (insideQuad) {
            if (z < (x - kInversePhiSquared * 0.5 / kSin36) * kTan54)
                return pentagon1((x - 0.5 / kSin36) * kPhi, z * kPhi, depth - 1);
            if (z < (x - kInversePhiSquared * 0.5 / kSin36) * kTan162) return diamond(-x * kPhi, z * kPhi, depth - 1, true);
            const double turnedX = x * kCos108 - z * kSin108 + kInversePhi * 0.5 / kSin36;
            const double turnedZ = z * kCos108 + x * kSin108;
            return pentagon2(turnedX * kPhi, turnedZ * kPhi, depth - 1, true);
        }
        if (z < (x + 0.5 / kSin36) * kTan18)
            return diamond((x + 0.5 / kSin36 - kInversePhiSquared * 0.5 / kSin36) * kPhi, z * kPhi, depth - 1, false);
        const double turnedX = -(x * kCos36 + z * kSin36) - kCos72 * 0.5 / kSin36;
        const double turnedZ = (z * kCos36 - x * kSin36) - kSin72 * 0.5 / kSin36;
        return pentagon3(turnedX * kPhi, turnedZ * kPhi, depth - 1, false);
    }
    pentagonSymmetry(x, z);
    return std::min(std::max(2.0 / 6 - pentagonDistance(x) / 6, 1.0 / 6 + kTilingEpsilon), 2.0 / 6 - kTilingEpsilon);
}

double pentagon3(double x, double z, int depth, bool insideWedge) {
    z = std::fabs(z);
    if (depth > 0) {
        if (insideWedge && (x > kInversePhiSquared * 0.5 * kCos72 / kSin36)) {
            const double turnedX = -(x - kInversePhiSquared * 0.5 * kCos72 / kSin36 - kInversePhi * 0.5 / kTan36);
            return pentagon2(turnedX * kPhi, z * kPhi, depth - 1, true);
        }
        if (!insideWedge && (x < 0.5 * kCos108 / kSin36)) {
            const double turnedX = x * kCos144 + z * kSin144 - 0.5 / kSin36;
            const double turnedZ = z * kCos144 - x * kSin144;
            return pentagon2(turnedX * kPhi, turnedZ * kPhi, depth - 1, false);
        }
        if (!insideWedge && (z > (x - kInversePhiSquared * 0.5 / kSin36) * kTan126)) {
            const double turnedX = -(x * kCos36 - z * kSin36) - kCos72 * 0.5 / kSin36;
            const double turnedZ = (z * kCos36 + x * kSin36) - kSin72 * 0.5 / kSin36;
            return pentagon3(turnedX * kPhi, turnedZ * kPhi, depth - 1, false);
        }
        return boat(x * kPhi, z * kPhi, depth - 1, insideWedge);
    }
    pentagonSymmetry(x, z);
    return std::min(std::max(3.0 / 6 - pentagonDistance(x) / 6, 2.0 / 6 + kTilingEpsilon), 3.0 / 6 - kTilingEpsilon);
}

double star(double x, double z, int depth) {
    z = std::fabs(z);
    if (depth > 0) {
        if (x < kInversePhi * 0.5 / kTan36) return pentagon1(x * kPhi, z * kPhi, depth - 1);
        return pentagon3(-(x - kInversePhi / kTan36) * kPhi, z * kPhi, depth - 1, true);
    }
    const double d = std::fabs(kSin162 * (x - kPhi * 0.5 / kSin36) - kCos162 * z) * 5.55 * kInversePhi;
    return std::min(std::max(4.0 / 6 - d / 6, 3.0 / 6 + kTilingEpsilon), 4.0 / 6 - kTilingEpsilon);
}

double boat(double x, double z, int depth, bool insideWedge) {
    z = std::fabs(z);
    if (depth > 0) {
        if (insideWedge && (x > kPhi * 0.5 * kCos108 / kSin36)) return pentagon1(-x * kPhi, z * kPhi, depth - 1);
        double turnedX = x, turnedZ = z;
        if (!insideWedge) {
            turnedX = x * kCos72 - z * kSin72;
            turnedZ = z * kCos72 + x * kSin72;
        }
        turnedX += 0.5 / kSin36;
        return pentagon3(turnedX * kPhi, turnedZ * kPhi, depth - 1, true);
    }
    const double d1 = std::fabs(x - kInversePhi * 0.5 * kCos72 / kSin36) * 5.55 * kInversePhi;
    x = -x;
    pentagonSymmetry(x, z);
    const double d2 = std::fabs(kSin162 * (x - kPhi * 0.5 / kSin36) - kCos162 * z) * 5.55 * kInversePhi;
    return std::min(max3(5.0 / 6 - d1 / 6, 5.0 / 6 - d2 / 6, 4.0 / 6 + kTilingEpsilon), 5.0 / 6 - kTilingEpsilon);
}

double diamond(double x, double z, int depth, bool sideA) {
    z = std::fabs(z);
    if (depth > 0) {
        if (sideA) return pentagon1(x * kPhi, z * kPhi, depth - 1);
        return pentagon3(x * kPhi, z * kPhi, depth - 1, true);
    }
    const double d = std::fabs(kSin18 * (x + kInversePhi * 0.5 / kSin36) - kCos18 * z) * 5.55 * kInversePhi;
    return std::min(std::max(6.0 / 6 - d / 6, 5.0 / 6 + kTilingEpsilon), 6.0 / 6 - kTilingEpsilon);
}

double pentagonsStars(double x, double z) {
    const double r = std::sqrt(x * x + z * z);
    if (r <= kEpsilon) return 1.0;
    pentagonSymmetry(x, z, r);
    const double distance = x * 2 * kTan36;
    int depth = std::max(0, int(std::ceil(std::log(distance) / std::log(kPhiSquared * kPhiSquared))));
    x *= std::pow(kInversePhiSquared * kInversePhiSquared, depth);
    z *= std::pow(kInversePhiSquared * kInversePhiSquared, depth);
    depth *= 4;
    return pentagon1(x, z, depth);
}

}  // namespace

// tiling 25, 26 or 27 at (x, z).
double penroseTiling(int number, double x, double z) {
    switch (number) {
    case 25: return pentagonsStars(x, z);
    case 26: return kitesOrRhombs(x, z, false);
    default: return kitesOrRhombs(x, z, true);
    }
}

}  // namespace povtrace
