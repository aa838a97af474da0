#include "scene/noise.h"

#include "scene/hash_table.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>

namespace povtrace {

namespace {

// POV-Ray's EPSILON, in the floor of negative coordinates below.
constexpr double kEpsilon = 1.0e-10;
// The lattice is offset by this much so that negative cells index the tables as positive ones do.
constexpr int kLatticeOffset = -10000;

// The gradient table of the lattice noise: 267 random values, each followed by its half, as POV-Ray
// lays it out (a cell reads entries 1, 2, 4 and 6 after its start, DNoise also 8 and 16 further on).
std::array<double, 534> buildGradientTable() {
    static constexpr double values[267] = {
    -1, 0.604974, -0.937102, 0.414115, 0.576226, -0.0161593, 0.432334, 0.103685,
    0.590539, 0.0286412, 0.46981, -0.84622, -0.0734112, -0.304097, -0.40206, -0.210132,
    -0.919127, 0.652033, -0.83151, -0.183948, -0.671107, 0.852476, 0.043595, -0.404532,
    0.75494, -0.335653, 0.618433, 0.605707, 0.708583, -0.477195, 0.899474, 0.490623,
    0.221729, -0.400381, -0.853727, -0.932586, 0.659113, 0.961303, 0.325948, -0.750851,
    0.842466, 0.734401, -0.649866, 0.394491, -0.466056, -0.434073, 0.109026, 0.0847028,
    -0.738857, 0.241505, 0.16228, -0.71426, -0.883665, -0.150408, -0.90396, -0.686549,
    -0.785214, 0.488548, 0.0246433, 0.142473, -0.602136, 0.375845, -0.00779736, 0.498955,
    -0.268147, 0.856382, -0.386007, -0.596094, -0.867735, -0.570977, -0.914366, 0.28896,
    0.672206, -0.233783, 0.94815, 0.895262, 0.343252, -0.173388, -0.767971, -0.314748,
    0.824308, -0.342092, 0.721431, -0.24004, -0.63653, 0.553277, 0.376272, 0.158984,
    -0.452659, 0.396323, -0.420676, -0.454154, 0.122179, 0.295857, 0.0664225, -0.202075,
    -0.724788, 0.453513, 0.224567, -0.908812, 0.176349, -0.320516, -0.697139, 0.742702,
    -0.900786, 0.471489, -0.133532, 0.119127, -0.889769, -0.23183, -0.669673, -0.046891,
    -0.803433, -0.966735, 0.475578, -0.652644, 0.0112459, -0.730007, 0.128283, 0.145647,
    -0.619318, 0.272023, 0.392966, 0.646418, -0.0207675, -0.315908, 0.480797, 0.535668,
    -0.250172, -0.83093, -0.653773, -0.443809, 0.119982, -0.897642, 0.89453, 0.165789,
    0.633875, -0.886839, 0.930877, -0.537194, 0.587732, 0.722011, -0.209461, -0.0424659,
    -0.814267, -0.919432, 0.280262, -0.66302, -0.558099, -0.537469, -0.598779, 0.929656,
    -0.170794, -0.537163, 0.312581, 0.959442, 0.722652, 0.499931, 0.175616, -0.534874,
    -0.685115, 0.444999, 0.17171, 0.108202, -0.768704, -0.463828, 0.254231, 0.546014,
    0.869474, 0.875212, -0.944427, 0.130724, -0.110185, 0.312184, -0.33138, -0.629206,
    0.0606546, 0.722866, -0.0979477, 0.821561, 0.0931258, -0.972808, 0.0318151, -0.867033,
    -0.387228, 0.280995, -0.218189, -0.539178, -0.427359, -0.602075, 0.311971, 0.277974,
    0.773159, 0.592493, -0.0331884, -0.630854, -0.269947, 0.339132, 0.581079, 0.209461,
    -0.317433, -0.284993, 0.181323, 0.341634, 0.804959, -0.229572, -0.758907, -0.336721,
    0.605463, -0.991272, -0.0188754, -0.300191, 0.368307, -0.176135, -0.3832, -0.749569,
    0.62356, -0.573938, 0.278309, -0.971313, 0.839994, -0.830686, 0.439078, 0.66128,
    0.694514, 0.0565042, 0.54342, -0.438804, -0.0228428, -0.687068, 0.857267, 0.301991,
    -0.494255, -0.941039, 0.775509, 0.410575, -0.362081, -0.671534, -0.348379, 0.932433,
    0.886442, 0.868681, -0.225666, -0.062211, -0.0976425, -0.641444, -0.848112, 0.724697,
    0.473503, 0.998749, 0.174701, 0.559625, -0.029099, -0.337392, -0.958129, -0.659785,
    0.236042, -0.246937, 0.659449, -0.027512, 0.821897, -0.226215, 0.0181735, 0.500481,
    -0.420127, -0.427878, 0.566186,
    };
    std::array<double, 534> table{};
    for (int i = 0; i < 267; ++i) {
        table[std::size_t(2 * i)] = values[i];
        table[std::size_t(2 * i + 1)] = values[i] * 0.5;
    }
    return table;
}

const std::array<double, 534>& gradientTable() {
    static const std::array<double, 534> table = buildGradientTable();
    return table;
}

double sCurve(double t) { return t * t * (3.0 - 2.0 * t); }

// One axis of a point on the lattice: the cell's table index and the offset within the cell.
struct LatticeAxis {
    int index;
    double offset;
};

LatticeAxis latticeAxis(double v) {
    // POV-Ray's floor: (int) truncation, nudged below for negative values.
    const int cell = v >= 0 ? int(v) : int(v - (1 - kEpsilon));
    return {(cell - kLatticeOffset) & 0xFFF, v - cell};
}

// The eight corners of the cell around a point, with their blending weights, shared by noise() and
// dnoise(): corner c has the gradient at table offset `entry[c]` and the point's offset `d[c]` from it.
struct Cell {
    int entry[8];
    double weight[8];
    glm::dvec3 d[8];
};

Cell cellAround(const glm::dvec3& p) {
    const auto& hash = povrayHashTable();
    const LatticeAxis ax = latticeAxis(p.x), ay = latticeAxis(p.y), az = latticeAxis(p.z);
    const double sx = sCurve(ax.offset), sy = sCurve(ay.offset), sz = sCurve(az.offset);
    const double tx = 1 - sx, ty = 1 - sy, tz = 1 - sz;
    const auto hash2 = [&](int a, int b) { return int(hash[std::size_t(int(hash[std::size_t(a)]) ^ b)]); };
    const int h00 = hash2(ax.index, ay.index), h10 = hash2(ax.index + 1, ay.index);
    const int h01 = hash2(ax.index, ay.index + 1), h11 = hash2(ax.index + 1, ay.index + 1);
    const auto entry = [&](int h, int z) { return (hash[std::size_t(h ^ z)] & 0xFF) * 2; };
    const double x0 = ax.offset, x1 = ax.offset - 1, y0 = ay.offset, y1 = ay.offset - 1;
    const double z0 = az.offset, z1 = az.offset - 1;
    // Corners in the order POV-Ray's Noise sums them.
    return Cell{{entry(h00, az.index), entry(h10, az.index), entry(h01, az.index), entry(h11, az.index),
                 entry(h00, az.index + 1), entry(h10, az.index + 1), entry(h01, az.index + 1), entry(h11, az.index + 1)},
                {tx * ty * tz, sx * ty * tz, tx * sy * tz, sx * sy * tz, tx * ty * sz, sx * ty * sz, tx * sy * sz, sx * sy * sz},
                {{x0, y0, z0}, {x1, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x0, y0, z1}, {x1, y0, z1}, {x0, y1, z1}, {x1, y1, z1}}};
}

double corner(const double* m, double weight, const glm::dvec3& d) {
    return weight * (m[1] + m[2] * d.x + m[4] * d.y + m[6] * d.z);
}

// ---- Perlin's gradient noise, generator 3

constexpr int kSolidEntries = 2048;
constexpr double kRollover = 10000000.023157213;

struct SolidNoiseTables {
    std::array<int, 2 * (kSolidEntries + 1)> permutation{};
    std::array<glm::dvec3, 2 * (kSolidEntries + 1)> gradients{};
};

SolidNoiseTables buildSolidNoiseTables() {
    SolidNoiseTables t;
    // POV-Ray's generator from seed 1: random gradients uniform on the unit sphere, then a permutation.
    std::uint32_t state = 1;
    const auto next = [&] {
        state = state * 1812433253u + 12345u;
        return int((state >> 16) & 0x7FFF);
    };
    for (int i = 0; i < kSolidEntries; ++i) {
        glm::dvec3 v;
        double s;
        do {
            for (int j = 0; j < 3; ++j) v[j] = double((next() % (kSolidEntries << 1)) - kSolidEntries) / double(kSolidEntries);
            s = v.x * v.x + v.y * v.y + v.z * v.z;
        } while (s > 1.0 || s < 1.0e-5);
        t.gradients[std::size_t(i)] = v * (1.0 / std::sqrt(s));
    }
    for (int i = 0; i < kSolidEntries; ++i) t.permutation[std::size_t(i)] = i;
    for (int i = kSolidEntries; i > 0; i -= 2) {
        const int k = t.permutation[std::size_t(i)];
        const int j = next() % kSolidEntries;
        t.permutation[std::size_t(i)] = t.permutation[std::size_t(j)];
        t.permutation[std::size_t(j)] = k;
    }
    for (int i = 0; i < kSolidEntries + 2; ++i) {
        t.permutation[std::size_t(kSolidEntries + i)] = t.permutation[std::size_t(i)];
        t.gradients[std::size_t(kSolidEntries + i)] = t.gradients[std::size_t(i)];
    }
    return t;
}

const SolidNoiseTables& solidNoiseTables() {
    static const SolidNoiseTables tables = buildSolidNoiseTables();
    return tables;
}

double lerp(double t, double a, double b) { return a + t * (b - a); }

double solidNoise(const glm::dvec3& p) {
    const SolidNoiseTables& t = solidNoiseTables();
    int b0[3], b1[3];
    double r0[3], r1[3];
    for (int i = 0; i < 3; ++i) {
        const double v = p[i] + kRollover;
        const int cell = int(std::floor(v));
        b0[i] = cell & (kSolidEntries - 1);
        b1[i] = (b0[i] + 1) & (kSolidEntries - 1);
        r0[i] = v - cell;
        r1[i] = r0[i] - 1.0;
    }
    const auto perm = [&](int i) { return t.permutation[std::size_t(i)]; };
    const int i = perm(b0[0]), j = perm(b1[0]);
    const int b00 = perm(i + b0[1]), b10 = perm(j + b0[1]), b01 = perm(i + b1[1]), b11 = perm(j + b1[1]);
    const double sx = sCurve(r0[0]), sy = sCurve(r0[1]), sz = sCurve(r0[2]);
    const auto at = [&](int g, double rx, double ry, double rz) {
        const glm::dvec3& q = t.gradients[std::size_t(g)];
        return rx * q.x + ry * q.y + rz * q.z;
    };
    double a = lerp(sx, at(b00 + b0[2], r0[0], r0[1], r0[2]), at(b10 + b0[2], r1[0], r0[1], r0[2]));
    double b = lerp(sx, at(b01 + b0[2], r0[0], r1[1], r0[2]), at(b11 + b0[2], r1[0], r1[1], r0[2]));
    const double c = lerp(sy, a, b);
    a = lerp(sx, at(b00 + b1[2], r0[0], r0[1], r1[2]), at(b10 + b1[2], r1[0], r0[1], r1[2]));
    b = lerp(sx, at(b01 + b1[2], r0[0], r1[1], r1[2]), at(b11 + b1[2], r1[0], r1[1], r1[2]));
    const double d = lerp(sy, a, b);
    return lerp(sz, c, d);
}

double clamp01(double v) {
    if (v < 0.0) v = 0.0;
    if (v > 1.0) v = 1.0;
    return v;
}

}  // namespace

double noise(const glm::dvec3& p, int generator) {
    // The 1.59 and 0.985 correct the bias of the gradient table (POV-Ray's constants).
    if (generator == 3) return clamp01(0.5 * (1.59 * solidNoise(p) + 0.985));
    const Cell cell = cellAround(p);
    const double* table = gradientTable().data();
    double sum = 0.0;
    for (int c = 0; c < 8; ++c) {
        const double term = corner(table + cell.entry[c], cell.weight[c], cell.d[c]);
        sum = c == 0 ? term : sum + term;
    }
    // Generator 2 stretches the measured range [-1.05242, 0.988997] to [0, 1].
    if (generator == 2) return clamp01((sum + 1.05242) * 0.48985582);
    return clamp01(sum + 0.5);
}

glm::dvec3 dnoise(const glm::dvec3& p) {
    const Cell cell = cellAround(p);
    const double* table = gradientTable().data();
    // POV-Ray's DNoise visits the corners in its own order, which the sums' rounding remembers.
    static constexpr int order[8] = {0, 1, 3, 2, 6, 7, 5, 4};
    glm::dvec3 result{0.0};
    for (int k = 0; k < 8; ++k) {
        const int c = order[k];
        const double* m = table + cell.entry[c];
        const glm::dvec3 term{corner(m, cell.weight[c], cell.d[c]), corner(m + 8, cell.weight[c], cell.d[c]),
                              corner(m + 16, cell.weight[c], cell.d[c])};
        result = k == 0 ? term : result + term;
    }
    return result;
}

double turbulence(const glm::dvec3& p, const TurbulenceParameters& parameters, int generator) {
    // Generators 2 and 3 spread the first octave to [0, 1] and the others around it.
    const auto octave = [&](const glm::dvec3& at) {
        return generator > 1 ? 2.0 * noise(at, generator) - 0.5 : noise(at, generator);
    };
    double value = octave(p);
    if (generator > 1) value = std::min(std::max(value, 0.0), 1.0);
    double l = parameters.lambda, o = parameters.omega;
    for (int i = 2; i <= parameters.octaves; ++i) {
        value += o * octave(p * l);
        if (i < parameters.octaves) {
            l *= parameters.lambda;
            o *= parameters.omega;
        }
    }
    return value;
}

glm::dvec3 dturbulence(const glm::dvec3& p, const TurbulenceParameters& parameters) {
    glm::dvec3 result = dnoise(p);
    double l = parameters.lambda, o = parameters.omega;
    for (int i = 2; i <= parameters.octaves; ++i) {
        const glm::dvec3 value = dnoise(p * l);
        result.x += o * value.x;
        result.y += o * value.y;
        result.z += o * value.z;
        if (i < parameters.octaves) {
            l *= parameters.lambda;
            o *= parameters.omega;
        }
    }
    return result;
}

}  // namespace povtrace
