#include "scene/function_library.h"

#include "scene/noise.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

// Each function sees its arguments as a[0..2] = x, y, z and p(i) = a[3 + i], its own parameters, and
// may overwrite them, as POV-Ray's do. Many surfaces end in "field strength times the polynomial,
// clamped to +-10" (clamped()). Formulas, odd constants and quirks are POV-Ray 3.7's: f_enneper's
// integer divisions (2/3 is 0 in C) are kept as the zeros they are.

namespace povtrace {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kRadiansPerDegree = 0.01745329251994329576;

struct Args {
    double* a;
    double& x() { return a[0]; }
    double& y() { return a[1]; }
    double& z() { return a[2]; }
    double p(int i) const { return a[3 + i]; }
};

// POV-Ray's min and max: the first argument wins ties and NaNs compare as in `a < b ? a : b`.
double mn(double a, double b) { return a < b ? a : b; }
double mx(double a, double b) { return a > b ? a : b; }

double clamped(double strength, double r) { return mn(10.0, mx(strength * r, -10.0)); }

// The "SOR" switch of the 2-d curves: when `on` > 0, the curve drawn in the x-y plane is spun about
// the y axis at distance `offset`, tilted by `angle` degrees. Updates x, y and their squares.
void revolve(Args& q, double& x2, double& y2, double on, double offset, double angle) {
    if (!(on > 0)) return;
    x2 = std::sqrt(x2 + q.z() * q.z()) - offset;
    const double th = angle * kRadiansPerDegree;
    if (th != 0) {
        q.x() = x2 * std::cos(th) - q.y() * std::sin(th);
        q.y() = x2 * std::sin(th) + q.y() * std::cos(th);
    } else {
        q.x() = x2;
    }
    x2 = q.x() * q.x();
    y2 = q.y() * q.y();
}

// x^e + z^e for the helices' and spiral's cross sections: 1 circle, 2 diamond, 0 square, else rounded.
double crossSection(double u, double v, double shape) {
    if (shape != 0) {
        const double e = 2.0 / shape;
        return std::pow(std::pow(std::fabs(u), e) + std::pow(std::fabs(v), e), shape * 0.5);
    }
    return mx(std::fabs(u), std::fabs(v));
}

glm::dvec3 point(Args& q) { return {q.x(), q.y(), q.z()}; }
int generatorOf(double parameter) { return int(parameter) & 3; }

double f_algbr_cyl1(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(2), q.p(3), q.p(4));
    q.x() = std::fabs(q.x());
    const double r = -(x2 * q.x() - x2 + y2);
    return -mn(q.p(1), mx(q.p(0) * r, -q.p(1)));
}

double f_algbr_cyl2(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(2), q.p(3), q.p(4));
    const double r = -(2 * x2 * x2 - 3 * x2 * q.y() + y2 - 2 * y2 * q.y() + y2 * y2);
    return mn(q.p(1), mx(q.p(0) * r, -q.p(1)));
}

double f_algbr_cyl3(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(2), q.p(3), q.p(4));
    const double r = -(x2 * x2 + x2 * y2 - 2 * x2 * q.y() - q.x() * y2 + y2);
    return mn(q.p(1), mx(q.p(0) * r, -q.p(1)));
}

double f_algbr_cyl4(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(2), q.p(3), q.p(4));
    const double r = -(x2 * x2 + y2 * y2 + 2 * x2 * y2 + 3 * x2 * q.y() - y2 * q.y());
    return mn(q.p(1), mx(q.p(0) * r, -q.p(1)));
}

double f_bicorn(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double s = q.p(1) * q.p(1);
    const double r2 = x2 + z2 + 2 * q.p(1) * q.y() - s;
    return clamped(q.p(0), y2 * (s - (x2 + z2)) - r2 * r2);
}

double f_bifolia(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), z2 = q.z() * q.z();
    const double s = x2 + q.y() * q.y() + z2;
    return clamped(q.p(0), -(s * s - q.p(1) * (x2 + z2) * q.y()));
}

double f_blob(Args q, const FunctionContext&) {
    const double y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double half = q.p(0) * 0.5;
    double r = ((q.x() + half) * (q.x() + half) + y2 + z2) * q.p(2) * q.p(2);
    if (r > 1.) r = 1.;
    double t = ((q.x() - half) * (q.x() - half) + y2 + z2) * q.p(4) * q.p(4);
    if (t > 1) t = 1.;
    return -(q.p(1) * (1. - r) * (1. - r) + q.p(3) * (1. - t) * (1. - t));
}

double f_blob2(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double r = std::exp(-(x2 + y2 + z2) * q.p(1)) +
                     std::exp(-((q.x() - q.p(0)) * (q.x() - q.p(0)) + y2 + z2) * q.p(1));
    return q.p(3) - r * q.p(2);
}

double f_boy_surface(Args q, const FunctionContext&) {
    const double x = q.x(), y = q.y(), z = q.z();
    const double x2 = x * x, y2 = y * y, z2 = z * z;
    const double r2 = 1 - z, ph = x2 + y2;
    const double r =
        q.p(1) * (64 * r2 * r2 * r2 * z2 * z - 48 * r2 * r2 * z2 * (3 * x2 + 3 * y2 + 2 * z2) +
                  12 * r2 * z * (27 * ph * ph - 24 * z2 * ph + 36 * std::sqrt(2.0) * y * z * (y2 - 3 * x2) + 4 * z2 * z2) +
                  (9 * x2 + 9 * y2 - 2 * z2) *
                      (-81 * ph * ph - 72 * z2 * ph + 108 * std::sqrt(2.0) * x * z * (x2 - 3 * y2) + 4 * z2 * z2));
    return clamped(q.p(0), r);
}

double f_comma(Args q, const FunctionContext&) {
    if (q.x() == 0 && q.z() == 0) q.x() = 0.0001;
    const double s = q.p(0);
    const double th = std::atan2(q.z(), q.x());
    double r = std::sqrt((q.x() + s * 0.25) * (q.x() + s * 0.25) + q.z() * q.z());
    double t = std::cos(th * 0.5) * s * 0.5 - std::sqrt((r - s * 0.75) * (r - s * 0.75) + q.y() * q.y());
    t = mn(q.z(), t);
    r = s * 0.5 - std::sqrt((q.x() - s * 0.5) * (q.x() - s * 0.5) + q.z() * q.z() + q.y() * q.y());
    return -mx(t, r);
}

// exp(-(a x^2 + b y^2 + c z^2) * inverse size) for the three axis-stretched ellipsoids.
struct Ellipsoids {
    double e1, e2, e3;
};
Ellipsoids ellipsoids(Args& q) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double e = q.p(0), k = q.p(1);
    return {std::exp(-(x2 * e + y2 * e + z2) * k), std::exp(-(x2 * e + y2 + z2 * e) * k),
            std::exp(-(x2 + y2 * e + z2 * e) * k)};
}

double f_cross_ellipsoids(Args q, const FunctionContext&) {
    const Ellipsoids s = ellipsoids(q);
    const double r = mx(mx(s.e1, s.e2), s.e3);
    return q.p(3) - r * q.p(2);
}

double f_crossed_trough(Args q, const FunctionContext&) {
    return clamped(q.p(0), q.x() * q.x() * q.z() * q.z() - q.y());
}

double f_cubic_saddle(Args q, const FunctionContext&) {
    return clamped(q.p(0), -(q.x() * q.x() * q.x() - q.y() * q.y() * q.y() - q.z()));
}

// f_cushion and f_odd share their polynomial but for the order of one product.
double f_cushion(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z(), z = q.z();
    const double r = z2 * x2 - z2 * z2 - 2 * z * x2 + 2 * z2 * z + x2 - z2 - (x2 - z) * (x2 - z) - y2 * y2 -
                     2 * x2 * y2 - y2 * z2 + 2 * y2 * z + y2;
    return clamped(q.p(0), r);
}

double f_devils_curve(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    return clamped(q.p(0), -(x2 * x2 + 2 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2));
}

double f_devils_curve_2d(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(3), q.p(4), q.p(5));
    return clamped(q.p(0), -(x2 * (x2 - q.p(1) * q.p(1)) - y2 * (y2 - q.p(2) * q.p(2))));
}

double f_dupin_cyclid(Args q, const FunctionContext&) {
    const double x = q.x(), y = q.y();
    const double x2 = x * x, y2 = y * y, z2 = q.z() * q.z();
    const double r2 = q.p(5) * q.p(5);
    const double ph = q.p(2) * q.p(2), th = q.p(4) * q.p(4);
    const double p1 = ph - th - (q.p(3) + q.p(1)) * (q.p(3) + q.p(1));
    const double p2 = ph - th - (q.p(3) - q.p(1)) * (q.p(3) - q.p(1));
    const double p3 = q.p(3) * q.p(3), p4 = q.p(1) * q.p(1);
    const double r =
        -(p1 * p2 * (x2 * x2 + y2 * y2 + z2 * z2) + 2 * (p1 * p2 * (x2 * y2 + x2 * z2 + y2 * z2)) +
          2 * r2 * ((-th - p3 + ph + p4) * (2 * x * q.p(3) + 2 * y * q.p(4) - r2) - 4 * q.p(4) * ph * y) * (x2 + y2 + z2) +
          4 * r2 * r2 * (q.p(3) * x + q.p(4) * y) * (-r2 + q.p(4) * y + q.p(3) * x) + 4 * r2 * r2 * p4 * y2 +
          r2 * r2 * r2 * r2);
    return clamped(q.p(0), r);
}

double f_ellipsoid(Args q, const FunctionContext&) {
    return std::sqrt(q.x() * q.x() * q.p(0) * q.p(0) + q.y() * q.y() * q.p(1) * q.p(1) + q.z() * q.z() * q.p(2) * q.p(2));
}

double f_enneper(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    if (std::fabs(q.z()) < 0.2) q.z() = 0.2;
    // POV-Ray 3.7 writes 2/3, (1/4), (8/9) and 2/9 here: integer divisions, all zero.
    const double r = (y2 - x2) / (2 * q.z()) + 2 * z2 / 9 + 0;
    const double r2 = (y2 - x2) / (4 * q.z()) - 0 * (x2 + y2 + 0 * z2) + 0;
    return clamped(q.p(0), -(r * r * r - 6 * r2 * r2));
}

double f_flange_cover(Args q, const FunctionContext&) {
    const Ellipsoids s = ellipsoids(q);
    return q.p(3) - (s.e1 + s.e2 + s.e3) * q.p(2);
}

double f_folium_surface(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    return clamped(q.p(0), (y2 + z2) * (1 + (q.p(2) - 4 * q.p(1)) * q.x()) + x2 * (1 + q.p(2)));
}

double f_folium_surface_2d(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(3), q.p(4), q.p(5));
    return clamped(q.p(0), -(y2 * (1 + (q.p(2) - 4 * q.p(1)) * q.x()) + x2 * (1 + q.p(2))));
}

double f_glob(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x();
    return clamped(q.p(0), 0.5 * x2 * x2 * q.x() + 0.5 * x2 * x2 - (q.y() * q.y() + q.z() * q.z()));
}

double f_heart(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double s = 2 * x2 + y2 + z2 - 1;
    return clamped(q.p(0), -(s * s * s - 0.1 * x2 * z2 * q.z() - y2 * z2 * q.z()));
}

double f_helical_torus(Args q, const FunctionContext&) {
    double r2 = std::sqrt(q.x() * q.x() + q.z() * q.z());
    if (q.x() == 0 && q.z() == 0) q.x() = 0.000001;
    const double ph = std::atan2(q.x(), q.z());
    double t = std::atan2(r2 - q.p(0), q.y());
    const double r = std::sqrt((r2 - q.p(0)) * (r2 - q.p(0)) + q.y() * q.y());
    double th = std::fmod(ph * q.p(1) + t * q.p(2), kTwoPi);
    if (th < 0) th += kTwoPi;
    t = std::atan2((th - kPi) * q.p(8), r - q.p(5));
    t = std::cos(t * q.p(7) + ph * q.p(9)) * q.p(3) + q.p(4);
    r2 = q.p(4) + q.p(5) - q.p(0) - r2;
    th = th - kPi;
    t = t - mn(std::sqrt((r - q.p(5)) * (r - q.p(5)) + th * th * q.p(6)), r + q.p(5));
    return -mx(r2, t);
}

double f_helix1(Args q, const FunctionContext&) {
    const double r = std::sqrt(q.x() * q.x() + q.z() * q.z());
    if (q.x() == 0 && q.z() == 0) q.x() = 0.000001;
    double th = std::atan2(q.z(), q.x());
    th = std::fmod(th * q.p(0) + q.y() * q.p(1) * q.p(0), kTwoPi);
    if (th < 0) th += kTwoPi;
    q.z() = (th - kPi) / q.p(4) / (q.p(1) * q.p(0));
    q.x() = r - q.p(3);
    double r2;
    if (q.p(5) == 1) {
        r2 = std::sqrt(q.x() * q.x() + q.z() * q.z());
    } else {
        if (q.p(6) != 0) {
            const double c = std::cos(q.p(6) * kRadiansPerDegree), s = std::sin(q.p(6) * kRadiansPerDegree);
            const double x2 = q.x() * c - q.z() * s;
            q.z() = q.x() * s + q.z() * c;
            q.x() = x2;
        }
        r2 = crossSection(q.x(), q.z(), q.p(5));
    }
    return -q.p(2) + mn(q.p(3) + r, r2);
}

double f_helix2(Args q, const FunctionContext&) {
    const double angle = q.y() * q.p(1);
    const double c = std::cos(angle), s = std::sin(angle);
    const double x2 = q.x() - q.p(3) * c, z2 = q.z() - q.p(3) * s;
    q.x() = x2 * c + z2 * s;
    q.z() = -x2 * s + z2 * c;
    if (q.p(5) == 1) return std::sqrt(q.x() * q.x() + q.z() * q.z()) - q.p(2);
    return crossSection(q.x(), q.z(), q.p(5)) - q.p(2);
}

// The nearest hexagon centre's offset for f_hex_x and f_hex_y, folded into one 30-degree sector.
void hexCell(Args& q, double& x1, double& y1) {
    x1 = std::fabs(std::fmod(std::fabs(q.x()), std::sqrt(3.0)) - std::sqrt(3.0) / 2);
    y1 = std::fabs(std::fmod(std::fabs(q.y()), 3) - 1.5);
    const double x2 = std::sqrt(3.0) / 2 - x1, y2 = 1.5 - y1;
    if (x1 * x1 + y1 * y1 > x2 * x2 + y2 * y2) x1 = x2, y1 = y2;
}

double f_hex_x(Args q, const FunctionContext&) {
    double x1, y1;
    hexCell(q, x1, y1);
    if (std::atan2(y1, x1) < kPi / 6) return x1;
    return std::cos(kPi / 3) * x1 + std::sin(kPi / 3) * y1;
}

double f_hex_y(Args q, const FunctionContext&) {
    double x1, y1;
    hexCell(q, x1, y1);
    if (std::atan2(y1, x1) < kPi / 6) return y1;
    return std::fabs(-std::sin(kPi / 3) * x1 + std::cos(kPi / 3) * y1);
}

double f_hetero_mf(Args q, const FunctionContext&) {
    glm::dvec3 v = point(q);
    const int generator = generatorOf(q.p(5));
    const double h = q.p(0), lacunarity = q.p(1), octaves = q.p(2), offset = q.p(3), t = q.p(4);
    double signal = (noise(v, generator) * 2.0 - 1.0) + offset;
    v *= lacunarity;
    const double step = std::pow(lacunarity, -h);
    double ea = step;
    for (int i = 1; i < octaves; i++) {
        double increment = ((noise(v, generator) * 2.0 - 1.0) + offset) * ea;
        for (int p = int(t); p > 0; --p) increment *= signal;
        signal += increment;
        v *= lacunarity;
        ea *= step;
    }
    const double rest = octaves - int(octaves);
    if (rest != 0.0) {
        const double increment = ((noise(v, generator) * 2.0 - 1.0) + offset) * ea;
        signal += rest * increment * signal;
    }
    return signal;
}

double f_hunt_surface(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double s = x2 + y2 + z2 - 13, t = 3 * x2 + y2 - 4 * z2 - 12;
    return clamped(q.p(0), -(4 * s * s * s + 27 * t * t));
}

double f_hyperbolic_torus(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double ph = q.p(1) * q.p(1), th = q.p(2) * q.p(2);
    return clamped(q.p(0), -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z2 - 2 * (ph + th) * x2 + y2 * y2 - 2 * y2 * z2 +
                             2 * (ph - th) * y2 + z2 * z2 + 2 * (ph + th) * z2 + (ph - th) * (ph - th)));
}

double f_isect_ellipsoids(Args q, const FunctionContext&) {
    const Ellipsoids s = ellipsoids(q);
    const double r = mn(mn(s.e1, s.e2), s.e3);
    return q.p(3) - r * q.p(2);
}

double f_kampyle_of_eudoxus(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x();
    return clamped(q.p(0), -((q.y() * q.y() + q.z() * q.z()) - q.p(2) * q.p(2) * x2 * x2 +
                             q.p(2) * q.p(2) * q.p(1) * q.p(1) * x2));
}

double f_kampyle_of_eudoxus_2d(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(3), q.p(4), q.p(5));
    // POV-Ray multiplies by p(1) * p(2) here where the 3-d version has p(1) squared.
    return clamped(q.p(0), -(y2 - q.p(2) * q.p(2) * x2 * x2 + q.p(2) * q.p(2) * q.p(1) * q.p(2) * x2));
}

double f_klein_bottle(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double s = x2 + y2 + z2 - 2 * q.y() - 1;
    return clamped(q.p(0), -((x2 + y2 + z2 + 2 * q.y() - 1) * (s * s - 8 * z2) + 16 * q.x() * q.z() * s));
}

double f_kummer_surface_v1(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    return clamped(q.p(0), -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1));
}

double f_kummer_surface_v2(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    return clamped(q.p(0), -(x2 * x2 + y2 * y2 + z2 * z2 + q.p(1) * (x2 + y2 + z2) + q.p(2) * (x2 * y2 + x2 * z2 + y2 * z2) +
                             q.p(3) * q.x() * q.y() * q.z() - 1));
}

double f_lemniscate_of_gerono(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    return clamped(q.p(0), -(x2 * x2 - x2 + y2 + z2));
}

double f_lemniscate_of_gerono_2d(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(3), q.p(4), q.p(5));
    return clamped(q.p(0), -(y2 - q.p(2) * q.p(2) * q.p(1) * q.p(1) * x2 + q.p(2) * q.p(2) * x2 * x2));
}

double f_mesh1(Args q, const FunctionContext&) {
    const double th = kPi / q.p(0), ph = kPi / q.p(1);
    // One strand's distance: the position across the strand `along` wraps every 2 * spacing.
    const auto strand = [&](double along, double spacing, double height) {
        double r = std::fmod(along, spacing * 2);
        if (r < 0) r += spacing * 2;
        r = std::fabs(r - spacing) * q.p(2);
        const double r2 = height * q.p(4);
        return -std::sqrt(r2 * r2 + r * r);
    };
    double t = strand(q.x(), q.p(0), q.y() - std::cos(q.z() * ph) * q.p(3));
    t = mx(strand(q.x() - q.p(0), q.p(0), q.y() + std::cos(q.z() * ph) * q.p(3)), t);
    t = mx(strand(q.z(), q.p(1), q.y() + std::cos(q.x() * th) * q.p(3)), t);
    return -mx(strand(q.z() - q.p(1), q.p(1), q.y() - std::cos(q.x() * th) * q.p(3)), t);
}

double f_mitre(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    return clamped(q.p(0), -(4 * x2 * (x2 + y2 + z2) - y2 * (1 - y2 - z2)));
}

double f_nodal_cubic(Args q, const FunctionContext&) {
    const double y = q.y(), z = q.z();
    return clamped(q.p(0), -(y * y * y + z * z * z - 6 * y * z));
}

double f_odd(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z(), z = q.z();
    const double r = z2 * x2 - z2 * z2 - 2 * z * x2 + 2 * z2 * z + x2 - z2 - (x2 - z) * (x2 - z) - y2 * y2 -
                     2 * y2 * x2 - y2 * z2 + 2 * y2 * z + y2;
    return clamped(q.p(0), r);
}

double f_ovals_of_cassini(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double r2 = x2 + y2 + z2 + q.p(1) * q.p(1);
    return clamped(q.p(0), -(r2 * r2 - q.p(3) * q.p(1) * q.p(1) * (x2 + z2) - q.p(2) * q.p(2)));
}

double f_paraboloid(Args q, const FunctionContext&) {
    return clamped(q.p(0), -(q.x() * q.x() - q.y() + q.z() * q.z()));
}

double f_parabolic_torus(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z(), z = q.z();
    const double ph = q.p(1) * q.p(1), th = q.p(2) * q.p(2);
    return clamped(q.p(0), -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z - (ph + th) * x2 + y2 * y2 - 2 * y2 * z +
                             (ph - th) * y2 + z2 + (ph + th) * z + (ph - th) * (ph - th)));
}

double f_ph(Args q, const FunctionContext&) { return std::atan2(std::sqrt(q.x() * q.x() + q.z() * q.z()), q.y()); }

double f_pillow(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    return clamped(q.p(0), x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2));
}

double f_piriform(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x();
    return -clamped(q.p(0), -((x2 * x2 - x2 * q.x()) + q.y() * q.y() + q.z() * q.z()));
}

double f_piriform_2d(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(4), q.p(5), q.p(6));
    return clamped(q.p(0), -(q.y() * q.y() - q.p(1) * q.p(3) * q.p(3) * x2 * q.x() - q.p(2) * q.p(3) * q.p(3) * x2 * x2));
}

double f_poly4(Args q, const FunctionContext&) {
    const double y = q.y(), y2 = y * y;
    double t = q.p(0) + q.p(1) * y + q.p(2) * y2 + q.p(3) * y2 * y + q.p(4) * y2 * y2;
    if (t < -5.) t = -5.;
    return -t + std::sqrt(q.x() * q.x() + q.z() * q.z());
}

double f_polytubes(Args q, const FunctionContext&) {
    const double y = q.y(), y2 = y * y;
    const double r2 = q.p(1) + q.p(2) * y + q.p(3) * y2 + q.p(4) * y2 * y + q.p(5) * y2 * y2;
    double r = -10000;
    for (int i = 0; i < int(q.p(0)); i++) {
        const double dx = q.x() - r2 * std::sin(2 * kPi / q.p(0) * i);
        const double dz = q.z() - r2 * std::cos(2 * kPi / q.p(0) * i);
        r = mx(r, -std::sqrt(dx * dx + dz * dz));
    }
    return -r;
}

double f_quantum(Args q, const FunctionContext&) {
    if (q.x() == 0 && q.z() == 0) q.x() = 1e-6;
    double r = std::sqrt(q.x() * q.x() + q.z() * q.z());
    const double th = std::cos(std::atan2(r, q.y()));
    r = std::sqrt(r * r + q.y() * q.y()) * 2.;
    const double t = r * r * std::exp(-r * 0.33333333) * (3. * th * th - 1);
    return (t * t - 12.0) * (-0.1);
}

double f_quartic_paraboloid(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), z2 = q.z() * q.z();
    return clamped(q.p(0), -(x2 * x2 + z2 * z2 - q.y()));
}

double f_quartic_saddle(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), z2 = q.z() * q.z();
    return clamped(q.p(0), -(x2 * x2 - z2 * z2 - q.y()));
}

double f_quartic_cylinder(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), z2 = q.z() * q.z();
    return clamped(q.p(0), -((x2 + z2) * q.y() * q.y() + q.p(2) * q.p(2) * (x2 + z2) - q.p(2) * q.p(2) * q.p(1) * q.p(1)));
}

double f_r(Args q, const FunctionContext&) { return std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z()); }

double f_ridge(Args q, const FunctionContext&) {
    const glm::dvec3 p = point(q);
    const int generator = generatorOf(q.p(5));
    const double lambda = q.p(0), omega = q.p(2), off = q.p(3), ridge = q.p(4);
    const int octaves = int(q.p(1));
    double l = lambda, o = omega, total = 1.0;
    const double rscale = 1.0 / mx(ridge, 1.0 - ridge);
    const double scale = 1.0 / mx(off, 1.0 - off);
    const double rest = q.p(1) - double(octaves);
    double v = std::fabs(noise(p, generator) - ridge) * rscale;
    double value = v - off;
    for (int i = 2; i <= octaves; i++) {
        v = std::fabs(noise(p * l, generator) - ridge) * rscale;
        value += o * (v - off);
        total += o;
        l *= lambda;
        o *= omega;
    }
    if (rest != 0.0) {
        v = std::fabs(noise(p * l, generator) - ridge) * rscale;
        value += o * (v - off) * rest;
        total += o * rest;
    }
    return value * scale / total;
}

double f_ridged_mf(Args q, const FunctionContext&) {
    glm::dvec3 v = point(q);
    const int generator = generatorOf(q.p(5));
    const double h = q.p(0), lacunarity = q.p(1), octaves = q.p(2), offset = q.p(3), gain = q.p(4);
    // POV-Ray tabulates lacunarity^(-h i) once per function; computed as it goes here, to the same values.
    const auto ridged = [&](const glm::dvec3& at) {
        double s = noise(at, generator) * 2.0 - 1.0;
        if (s < 0.0) s = -s;
        s = offset - s;
        return s * s;
    };
    double signal = ridged(v);
    double result = signal;
    double frequency = 1.0;
    for (int i = 1; i < octaves; i++) {
        frequency *= lacunarity;
        v *= lacunarity;
        double weight = signal * gain;
        if (weight > 1.0) weight = 1.0;
        if (weight < 0.0) weight = 0.0;
        signal = ridged(v) * weight;
        result += signal * std::pow(frequency, -h);
    }
    return result;
}

double f_rounded_box(Args q, const FunctionContext&) {
    const double r = q.p(0);
    double x2 = q.p(1) - r, y2 = q.p(2) - r, z2 = q.p(3) - r;
    const double x3 = q.x() < x2 ? 0 : q.x() - x2;
    const double y3 = q.y() < y2 ? 0 : q.y() - y2;
    const double z3 = q.z() < z2 ? 0 : q.z() - z2;
    x2 = r - q.p(1), y2 = r - q.p(2), z2 = r - q.p(3);
    q.x() = mx(q.x() > x2 ? 0 : x2 - q.x(), x3);
    q.y() = mx(q.y() > y2 ? 0 : y2 - q.y(), y3);
    q.z() = mx(q.z() > z2 ? 0 : z2 - q.z(), z3);
    return -r + std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z()) - 1e-6;
}

double f_sphere(Args q, const FunctionContext&) {
    return -q.p(0) + std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
}

double f_spikes(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double e = q.p(0), k = q.p(1);
    const double r = std::exp(-(x2 + y2 + z2) * q.p(3)) * q.p(4) - std::exp(-(x2 * e + y2 * e + z2) * k) -
                     std::exp(-(x2 * e + y2 + z2 * e) * k) - std::exp(-(x2 + y2 * e + z2 * e) * k);
    return -r * q.p(2);
}

double f_spikes_2d(Args q, const FunctionContext&) {
    return -(q.p(0) * std::cos(q.p(1) * q.x()) * std::cos(q.p(2) * q.z()) *
                 std::exp(-q.p(3) * (q.x() * q.x() + q.z() * q.z())) -
             q.y());
}

double f_spiral(Args q, const FunctionContext&) {
    double r = std::sqrt(q.x() * q.x() + q.z() * q.z());
    if (q.x() == 0 && q.z() == 0) q.x() = 0.000001;
    const double th = std::atan2(q.z(), q.x());
    r = r + q.p(0) * th / kTwoPi;
    double r2 = std::fmod(r, q.p(0)) - q.p(0) * 0.5;
    if (q.p(5) == 1) {
        r2 = std::sqrt(r2 * r2 + q.y() * q.y());
    } else if (q.p(5) != 0) {
        const double e = 2 / q.p(5);
        r2 = std::pow(std::pow(std::fabs(r2), e) + std::pow(std::fabs(q.y()), e), 1. / e);
    } else {
        r2 = mx(std::fabs(r2), std::fabs(q.y()));
    }
    r = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
    return -mn(q.p(2) - r, q.p(1) - mn(r2, r));
}

double f_steiners_roman(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    return clamped(q.p(0), -(x2 * y2 + x2 * z2 + y2 * z2 + q.x() * q.y() * q.z()));
}

double f_strophoid(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x();
    const double r2 = q.p(3) * q.p(3);
    return clamped(q.p(0), -((q.p(2) - q.x()) * (q.y() * q.y() + q.z() * q.z()) - r2 * q.p(1) * x2 - r2 * x2 * q.x()));
}

double f_strophoid_2d(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(4), q.p(5), q.p(6));
    const double r2 = q.p(3) * q.p(3);
    return clamped(q.p(0), -((q.p(2) - q.x()) * y2 - r2 * q.p(1) * x2 - r2 * x2 * q.x()));
}

double f_superellipsoid(Args q, const FunctionContext&) {
    const double p = 2 / q.p(0), n = 1 / q.p(1);
    return 1 - std::pow(std::pow(std::pow(std::fabs(q.x()), p) + std::pow(std::fabs(q.y()), p), q.p(0) * n) +
                            std::pow(std::fabs(q.z()), 2 * n),
                        q.p(1) * .5);
}

double f_th(Args q, const FunctionContext&) { return std::atan2(q.x(), q.z()); }

double f_torus(Args q, const FunctionContext&) {
    q.x() = std::sqrt(q.x() * q.x() + q.z() * q.z()) - q.p(0);
    return -q.p(1) + std::sqrt(q.x() * q.x() + q.y() * q.y());
}

double f_torus2(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    const double ph = q.p(1) * q.p(1), th = q.p(2) * q.p(2);
    return clamped(q.p(0), -(x2 * x2 + y2 * y2 + z2 * z2 + 2 * x2 * y2 + 2 * x2 * z2 + 2 * y2 * z2 - 2 * (ph + th) * x2 +
                             2 * (ph - th) * y2 - 2 * (ph + th) * z2 + (ph - th) * (ph - th)));
}

double f_torus_gumdrop(Args q, const FunctionContext&) {
    const double x2 = q.x() * q.x(), y2 = q.y() * q.y(), z2 = q.z() * q.z();
    return clamped(q.p(0), -(4 * (x2 * x2 + (y2 + z2) * (y2 + z2)) + 17 * x2 * (y2 + z2) - 20 * (x2 + y2 + z2) + 17));
}

double f_umbrella(Args q, const FunctionContext&) {
    return clamped(q.p(0), -(q.x() * q.x() - q.y() * q.z() * q.z()));
}

double f_witch_of_agnesi(Args q, const FunctionContext&) {
    return clamped(q.p(0), -(q.p(1) * (q.y() - 1) + (q.x() * q.x() + q.z() * q.z()) * q.y()));
}

double f_witch_of_agnesi_2d(Args q, const FunctionContext&) {
    double x2 = q.x() * q.x(), y2 = q.y() * q.y();
    revolve(q, x2, y2, q.p(3), q.p(4), q.p(5));
    return clamped(q.p(0), -(q.p(1) * q.p(1) * q.y() + x2 * q.y() - q.p(2)));
}

double f_noise3d(Args q, const FunctionContext& context) { return noise(point(q), context.noiseGenerator); }

// f_pattern is what `function { pattern { ... } }` compiles to in POV-Ray; patterns are not
// evaluated here, so it gives 0 and is marked unsupported.
double f_pattern(Args, const FunctionContext&) { return 0.0; }

double f_noise_generator(Args q, const FunctionContext&) { return noise(point(q), generatorOf(q.p(0))); }

template <double (*F)(Args, const FunctionContext&)>
double call(double* arguments, const FunctionContext& context) {
    return F(Args{arguments}, context);
}

}  // namespace

const std::vector<InternalFunction>& internalFunctions() {
    // Parameter counts include x, y and z.
    static const std::vector<InternalFunction> table = {
        {"f_algbr_cyl1", 8, call<f_algbr_cyl1>},                          // 0
        {"f_algbr_cyl2", 8, call<f_algbr_cyl2>},                          // 1
        {"f_algbr_cyl3", 8, call<f_algbr_cyl3>},                          // 2
        {"f_algbr_cyl4", 8, call<f_algbr_cyl4>},                          // 3
        {"f_bicorn", 5, call<f_bicorn>},                                  // 4
        {"f_bifolia", 5, call<f_bifolia>},                                // 5
        {"f_blob", 8, call<f_blob>},                                      // 6
        {"f_blob2", 7, call<f_blob2>},                                    // 7
        {"f_boy_surface", 5, call<f_boy_surface>},                        // 8
        {"f_comma", 4, call<f_comma>},                                    // 9
        {"f_cross_ellipsoids", 7, call<f_cross_ellipsoids>},              // 10
        {"f_crossed_trough", 4, call<f_crossed_trough>},                  // 11
        {"f_cubic_saddle", 4, call<f_cubic_saddle>},                      // 12
        {"f_cushion", 4, call<f_cushion>},                                // 13
        {"f_devils_curve", 4, call<f_devils_curve>},                      // 14
        {"f_devils_curve_2d", 9, call<f_devils_curve_2d>},                // 15
        {"f_dupin_cyclid", 9, call<f_dupin_cyclid>},                      // 16
        {"f_ellipsoid", 6, call<f_ellipsoid>},                            // 17
        {"f_enneper", 4, call<f_enneper>},                                // 18
        {"f_flange_cover", 7, call<f_flange_cover>},                      // 19
        {"f_folium_surface", 6, call<f_folium_surface>},                  // 20
        {"f_folium_surface_2d", 9, call<f_folium_surface_2d>},            // 21
        {"f_glob", 4, call<f_glob>},                                      // 22
        {"f_heart", 4, call<f_heart>},                                    // 23
        {"f_helical_torus", 13, call<f_helical_torus>},                   // 24
        {"f_helix1", 10, call<f_helix1>},                                 // 25
        {"f_helix2", 10, call<f_helix2>},                                 // 26
        {"f_hex_x", 4, call<f_hex_x>},                                    // 27
        {"f_hex_y", 4, call<f_hex_y>},                                    // 28
        {"f_hetero_mf", 9, call<f_hetero_mf>},                            // 29
        {"f_hunt_surface", 4, call<f_hunt_surface>},                      // 30
        {"f_hyperbolic_torus", 6, call<f_hyperbolic_torus>},              // 31
        {"f_isect_ellipsoids", 7, call<f_isect_ellipsoids>},              // 32
        {"f_kampyle_of_eudoxus", 6, call<f_kampyle_of_eudoxus>},          // 33
        {"f_kampyle_of_eudoxus_2d", 9, call<f_kampyle_of_eudoxus_2d>},    // 34
        {"f_klein_bottle", 4, call<f_klein_bottle>},                      // 35
        {"f_kummer_surface_v1", 4, call<f_kummer_surface_v1>},            // 36
        {"f_kummer_surface_v2", 7, call<f_kummer_surface_v2>},            // 37
        {"f_lemniscate_of_gerono", 4, call<f_lemniscate_of_gerono>},      // 38
        {"f_lemniscate_of_gerono_2d", 9, call<f_lemniscate_of_gerono_2d>},// 39
        {"f_mesh1", 8, call<f_mesh1>},                                    // 40
        {"f_mitre", 4, call<f_mitre>},                                    // 41
        {"f_nodal_cubic", 4, call<f_nodal_cubic>},                        // 42
        {"f_odd", 4, call<f_odd>},                                        // 43
        {"f_ovals_of_cassini", 7, call<f_ovals_of_cassini>},              // 44
        {"f_paraboloid", 4, call<f_paraboloid>},                          // 45
        {"f_parabolic_torus", 6, call<f_parabolic_torus>},                // 46
        {"f_ph", 3, call<f_ph>},                                          // 47
        {"f_pillow", 4, call<f_pillow>},                                  // 48
        {"f_piriform", 4, call<f_piriform>},                              // 49
        {"f_piriform_2d", 10, call<f_piriform_2d>},                       // 50
        {"f_poly4", 8, call<f_poly4>},                                    // 51
        {"f_polytubes", 9, call<f_polytubes>},                            // 52
        {"f_quantum", 4, call<f_quantum>},                                // 53
        {"f_quartic_paraboloid", 4, call<f_quartic_paraboloid>},          // 54
        {"f_quartic_saddle", 4, call<f_quartic_saddle>},                  // 55
        {"f_quartic_cylinder", 6, call<f_quartic_cylinder>},              // 56
        {"f_r", 3, call<f_r>},                                            // 57
        {"f_ridge", 9, call<f_ridge>},                                    // 58
        {"f_ridged_mf", 9, call<f_ridged_mf>},                            // 59
        {"f_rounded_box", 7, call<f_rounded_box>},                        // 60
        {"f_sphere", 4, call<f_sphere>},                                  // 61
        {"f_spikes", 8, call<f_spikes>},                                  // 62
        {"f_spikes_2d", 7, call<f_spikes_2d>},                            // 63
        {"f_spiral", 9, call<f_spiral>},                                  // 64
        {"f_steiners_roman", 4, call<f_steiners_roman>},                  // 65
        {"f_strophoid", 7, call<f_strophoid>},                            // 66
        {"f_strophoid_2d", 10, call<f_strophoid_2d>},                     // 67
        {"f_superellipsoid", 5, call<f_superellipsoid>},                  // 68
        {"f_th", 3, call<f_th>},                                          // 69
        {"f_torus", 5, call<f_torus>},                                    // 70
        {"f_torus2", 6, call<f_torus2>},                                  // 71
        {"f_torus_gumdrop", 4, call<f_torus_gumdrop>},                    // 72
        {"f_umbrella", 4, call<f_umbrella>},                              // 73
        {"f_witch_of_agnesi", 5, call<f_witch_of_agnesi>},                // 74
        {"f_witch_of_agnesi_2d", 9, call<f_witch_of_agnesi_2d>},          // 75
        {"f_noise3d", 3, call<f_noise3d>},                                // 76
        {"f_pattern", 3, call<f_pattern>, false},                         // 77
        {"f_noise_generator", 4, call<f_noise_generator>},                // 78
    };
    return table;
}

}  // namespace povtrace
