#include "geometry/julia_fractal_hits.h"
#include "geometry/per_thread.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

constexpr double kMarchTolerance = 1e-7;      // where bisection stops, and the nearest start
constexpr double kSlopeTolerance = 1e-8;      // below it the hypercomplex estimate's slope is not trusted
constexpr double kLargestRadius = 2.0;        // a quaternion set lies within it whatever its parameter
constexpr double kHypercomplexRadius = 4.0;

using Quad = glm::dvec4;  // x, y, z, w (POV-Ray's t)

// The orbit of the last point iterated on this thread. As in POV-Ray it is shared by every fractal
// and keeps what earlier orbits left beyond the current one's escape, which the normals may read.
std::vector<Quad>& orbit(int iterations) {
    struct Orbit {};
    std::vector<Quad>& stack = perThread<std::vector<Quad>, Orbit>();
    if (int(stack.size()) < iterations + 1) stack.resize(iterations + 1, Quad(0.0));
    return stack;
}

// ---- Complex functions, for the hypercomplex f(z) + c. Where a formula has no value the target is
// left as it was, as POV-Ray's are.

struct Complex {
    double x = 0, y = 0;
};

Complex multiply(Complex a, Complex b) { return {a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x}; }

void divide(Complex& target, Complex a, Complex b) {
    const double mod = b.x * b.x + b.y * b.y;
    if (mod == 0) return;
    const double re = b.x / mod, im = -b.y / mod;
    target = {a.x * re - a.y * im, a.x * im + a.y * re};
}

Complex complexSqrt(Complex z) {
    if (z.x == 0 && z.y == 0) return {};
    const double magnitude = std::sqrt(std::sqrt(z.x * z.x + z.y * z.y));
    const double angle = std::atan2(z.y, z.x) / 2;
    return {magnitude * std::cos(angle), magnitude * std::sin(angle)};
}

Complex complexLn(Complex z) { return {std::log(std::sqrt(z.x * z.x + z.y * z.y)), std::atan2(z.y, z.x)}; }

using ComplexFunction = void (*)(Complex& target, Complex z, Complex exponent);

void cExp(Complex& t, Complex z, Complex) {
    const double e = std::exp(z.x);
    t = {e * std::cos(z.y), e * std::sin(z.y)};
}
void cLn(Complex& t, Complex z, Complex) { t = complexLn(z); }
void cSin(Complex& t, Complex z, Complex) { t = {std::sin(z.x) * std::cosh(z.y), std::cos(z.x) * std::sinh(z.y)}; }
void cSinh(Complex& t, Complex z, Complex) { t = {std::sinh(z.x) * std::cos(z.y), std::cosh(z.x) * std::sin(z.y)}; }
void cCos(Complex& t, Complex z, Complex) { t = {std::cos(z.x) * std::cosh(z.y), -std::sin(z.x) * std::sinh(z.y)}; }
void cCosh(Complex& t, Complex z, Complex) { t = {std::cosh(z.x) * std::cos(z.y), std::sinh(z.x) * std::sin(z.y)}; }

// asin z = -i ln(i z + sqrt(1 - z^2))
void cAsin(Complex& t, Complex z, Complex) {
    Complex s = multiply(z, z);
    s = complexSqrt({1 - s.x, -s.y});
    const Complex l = complexLn({s.x - z.y, s.y + z.x});
    t = {l.y, -l.x};
}
// acos z = -i ln(z + sqrt(z^2 - 1))
void cAcos(Complex& t, Complex z, Complex) {
    Complex s = multiply(z, z);
    s = complexSqrt({s.x - 1, s.y});
    const Complex l = complexLn({s.x + z.x, s.y + z.y});
    t = {l.y, -l.x};
}
// asinh z = ln(z + sqrt(z^2 + 1)), acosh z = ln(z + sqrt(z^2 - 1))
void cAsinh(Complex& t, Complex z, Complex) {
    Complex s = multiply(z, z);
    s = complexSqrt({s.x + 1, s.y});
    t = complexLn({s.x + z.x, s.y + z.y});
}
void cAcosh(Complex& t, Complex z, Complex) {
    Complex s = multiply(z, z);
    s = complexSqrt({s.x - 1, s.y});
    t = complexLn({z.x + s.x, z.y + s.y});
}
// atanh z = ln((1 + z) / (1 - z)) / 2, with the real and imaginary axes apart.
void cAtanh(Complex& t, Complex z, Complex) {
    if (z.x == 0) {
        t = {0, std::atan(z.y)};
    } else if (std::abs(z.x) == 1.0 && z.y == 0) {
        return;
    } else if (std::abs(z.x) < 1.0 && z.y == 0) {
        t = {std::log((1 + z.x) / (1 - z.x)) / 2, 0};
    } else {
        Complex q;
        divide(q, {1 + z.x, z.y}, {1 - z.x, -z.y});
        q = complexLn(q);
        t = {0.5 * q.x, 0.5 * q.y};
    }
}
// atan z = i/2 ln((1 - i z) / (1 + i z))
void cAtan(Complex& t, Complex z, Complex) {
    if (z.x == 0 && z.y == 0) {
        t = {};
    } else if (z.y == 0) {
        t = {std::atan(z.x), 0};
    } else if (z.x == 0) {
        Complex h;
        cAtanh(h, {z.y, 0}, {});
        t = {-h.y, h.x};
    } else {
        const Complex iz{-z.y, z.x};
        Complex q;
        divide(q, {1 - iz.x, -iz.y}, {1 + iz.x, iz.y});
        q = complexLn(q);
        t = {-q.y * 0.5, 0.5 * q.x};
    }
}
void cTan(Complex& t, Complex z, Complex) {
    const double x = 2 * z.x, y = 2 * z.y;
    const double denominator = std::cos(x) + std::cosh(y);
    if (denominator == 0) return;
    t = {std::sin(x) / denominator, std::sinh(y) / denominator};
}
void cTanh(Complex& t, Complex z, Complex) {
    const double x = 2 * z.x, y = 2 * z.y;
    const double denominator = std::cosh(x) + std::cos(y);
    if (denominator == 0) return;
    t = {std::sinh(x) / denominator, std::sin(y) / denominator};
}
// z^p = exp(p ln z), flushed to zero where the exponential underflows.
void cPwr(Complex& t, Complex z, Complex p) {
    if (z.x == 0 && z.y == 0) {
        t = {};
        return;
    }
    const Complex e = multiply(complexLn(z), p);
    const double scale = e.x < -690 ? 0 : std::exp(e.x);
    t = {scale * std::cos(e.y), scale * std::sin(e.y)};
}

ComplexFunction complexFunction(JuliaFunction f) {
    switch (f) {
    case JuliaFunction::Exp: return cExp;
    case JuliaFunction::Ln: return cLn;
    case JuliaFunction::Sin: return cSin;
    case JuliaFunction::Asin: return cAsin;
    case JuliaFunction::Cos: return cCos;
    case JuliaFunction::Acos: return cAcos;
    case JuliaFunction::Tan: return cTan;
    case JuliaFunction::Atan: return cAtan;
    case JuliaFunction::Sinh: return cSinh;
    case JuliaFunction::Asinh: return cAsinh;
    case JuliaFunction::Cosh: return cCosh;
    case JuliaFunction::Acosh: return cAcosh;
    case JuliaFunction::Tanh: return cTanh;
    case JuliaFunction::Atanh: return cAtanh;
    case JuliaFunction::Pwr: return cPwr;
    default: return nullptr;
    }
}

// ---- Hypercomplex numbers: commutative, so a function of z is a pair of complex functions of
// (x - w) + i (y + z) and (x + w) + i (y - z).

Quad hyperMultiply(const Quad& a, const Quad& b) {
    return {a.x * b.x - a.y * b.y - a.z * b.z + a.w * b.w, a.y * b.x + a.x * b.y - a.w * b.z - a.z * b.w,
            a.z * b.x - a.w * b.y + a.x * b.z - a.y * b.w, a.w * b.x + a.z * b.y + a.y * b.z + a.x * b.w};
}

Quad hyperSquare(const Quad& q) {
    return {q.x * q.x - q.y * q.y - q.z * q.z + q.w * q.w, 2.0 * (q.x * q.y - q.z * q.w),
            2.0 * (q.z * q.x - q.w * q.y), 2.0 * (q.w * q.x + q.z * q.y)};
}

// 1/q; false (and `r` untouched) where q is a divisor of zero.
bool hyperReciprocal(const Quad& q, Quad& r) {
    const double x = q.x, y = q.y, z = q.z, w = q.w;
    const double det = ((x - w) * (x - w) + (y + z) * (y + z)) * ((x + w) * (x + w) + (y - z) * (y - z));
    if (det == 0.0) return false;
    const double mod = x * x + y * y + z * z + w * w;
    const double k = x * w - y * z;
    r = {(x * mod - 2 * w * k) / det, (-y * mod - 2 * z * k) / det, (-z * mod - 2 * y * k) / det,
         (w * mod - 2 * x * k) / det};
    return true;
}

Quad hyperFunction(ComplexFunction f, const Quad& q, Complex exponent) {
    Complex ra, rb;
    f(ra, {q.x - q.w, q.y + q.z}, exponent);
    f(rb, {q.x + q.w, q.y - q.z}, exponent);
    return {0.5 * (ra.x + rb.x), 0.5 * (ra.y + rb.y), 0.5 * (ra.y - rb.y), 0.5 * (rb.x - ra.x)};
}

// ---- The iteration rules, one per algebra and function POV-Ray tells apart.

enum class Rule {
    QuaternionSquare,
    QuaternionCube,
    HypercomplexSquare,
    HypercomplexCube,  // POV-Ray 3.7 iterates z^2 + c for it too, with the normal lacking its scale
    HypercomplexReciprocal,
    HypercomplexFunction,
};

Rule ruleOf(const JuliaFractal& j) {
    if (j.algebra == JuliaAlgebra::Quaternion) return j.function == JuliaFunction::Cube ? Rule::QuaternionCube : Rule::QuaternionSquare;
    switch (j.function) {
    case JuliaFunction::Sqr: return Rule::HypercomplexSquare;
    case JuliaFunction::Cube: return Rule::HypercomplexCube;
    case JuliaFunction::Reciprocal: return Rule::HypercomplexReciprocal;
    default: return Rule::HypercomplexFunction;
    }
}

struct Julia {
    const JuliaFractal& shape;
    Rule rule;
    ComplexFunction function;
    double exitValue;   // |q|^2 beyond which an orbit has escaped
    double step;        // 1/precision: the least step of the march
    Quad c;

    explicit Julia(const JuliaFractal& j)
        : shape(j), rule(ruleOf(j)), function(complexFunction(j.function)), step(1.0 / std::max(j.precision, 1.0)),
          c(j.parameter) {
        const double r = juliaBoundingRadius(j);
        exitValue = j.algebra == JuliaAlgebra::Quaternion ? r * r + kMarchTolerance : 16.0;
    }

    bool quaternion() const { return rule == Rule::QuaternionSquare || rule == Rule::QuaternionCube; }

    Quad start(const glm::dvec3& p) const {
        const glm::dvec4& n = shape.sliceNormal;
        return {p.x, p.y, p.z, (shape.sliceDistance - n.x * p.x - n.y * p.y - n.z * p.z) / n.w};
    }

    // |q|^2 summed in the order POV-Ray's rule sums it (the orders round differently).
    double norm(const Quad& q) const {
        switch (rule) {
        case Rule::QuaternionSquare:
        case Rule::QuaternionCube: return (q.y * q.y + q.z * q.z + q.w * q.w) + q.x * q.x;
        case Rule::HypercomplexSquare: return (q.x * q.x + q.w * q.w) + (q.y * q.y + q.z * q.z);
        default: return q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
        }
    }

    Quad next(const Quad& q, Quad& held) const {
        switch (rule) {
        case Rule::QuaternionSquare: {
            const double d = q.y * q.y + q.z * q.z + q.w * q.w, x2 = q.x * q.x, x = 2.0 * q.x;
            return {x2 - d + c.x, x * q.y + c.y, x * q.z + c.z, x * q.w + c.w};
        }
        case Rule::QuaternionCube: {
            const double d = q.y * q.y + q.z * q.z + q.w * q.w, x2 = q.x * q.x, k = 3.0 * x2 - d;
            return {q.x * (x2 - 3.0 * d) + c.x, q.y * k + c.y, q.z * k + c.z, q.w * k + c.w};
        }
        case Rule::HypercomplexSquare: {
            const double yz = q.y * q.y + q.z * q.z, xw = q.x * q.x + q.w * q.w;
            return {xw - yz + c.x, 2.0 * (q.x * q.y - q.z * q.w) + c.y, 2.0 * (q.x * q.z - q.w * q.y) + c.z,
                    2.0 * (q.x * q.w + q.y * q.z) + c.w};
        }
        case Rule::HypercomplexCube: return hyperSquare(q) + c;
        case Rule::HypercomplexReciprocal:
            hyperReciprocal(q, held);
            return held + c;
        case Rule::HypercomplexFunction: return hyperFunction(function, q, {shape.exponent.x, shape.exponent.y}) + c;
        }
        return q;
    }

    // Iterates from p, filling the orbit; the step at which it escaped (with |q|^2 there), or 0.
    int iterate(const glm::dvec3& p, std::vector<Quad>& s, double& escapeNorm) const {
        s[0] = start(p);
        Quad held(0.0);
        for (int i = 1; i <= shape.maxIteration; ++i) {
            const double n = norm(s[i - 1]);
            if (n > exitValue) {
                escapeNorm = n;
                return i;
            }
            s[i] = next(s[i - 1], held);
        }
        return 0;
    }

    // The normal (the gradient of the orbit's end point's norm, up to scale) from the orbit's first
    // `last` + 1 points.
    glm::dvec3 normal(int last, const std::vector<Quad>& s) const {
        if (quaternion()) {
            // The rows of the Jacobian of q -> q_last for x, y, z, applied to q_last.
            Quad rows[3] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
            for (int i = 1; i <= last; ++i) {
                const Quad& q = s[i - 1];
                for (Quad& n : rows) {
                    if (rule == Rule::QuaternionSquare) {
                        const double t = n.x * q.x - n.y * q.y - n.z * q.z - n.w * q.w;
                        n = {t, n.x * q.y + q.x * n.y, n.x * q.z + q.x * n.z, n.x * q.w + q.x * n.w};
                    } else {
                        const double d = q.y * q.y + q.z * q.z + q.w * q.w, x2 = q.x * q.x;
                        const double x3 = x2 - d, x4 = 3.0 * x2 - d;
                        const double a = 2.0 * (n.y * q.y + n.z * q.z + n.w * q.w), b = 6.0 * q.x * n.x - a;
                        n = {(n.x * x3 - q.x * a) * 3.0, n.y * x4 + q.y * b, n.z * x4 + q.z * b, n.w * x4 + q.w * b};
                    }
                }
            }
            const Quad& e = s[last];
            return {glm::dot(rows[0], e), glm::dot(rows[1], e), glm::dot(rows[2], e)};
        }
        // Hypercomplex: the product of the derivatives along the orbit, then against its end.
        Quad d = s[0], held(0.0);
        double scale = 1.0;
        for (int i = 1; i < last; ++i) {
            switch (rule) {
            case Rule::HypercomplexSquare:
                d = hyperMultiply(s[i], d);
                scale *= 2.0;
                break;
            case Rule::HypercomplexCube: d = hyperMultiply(s[i], d); break;
            case Rule::HypercomplexReciprocal:
                hyperReciprocal(s[i], held);
                d = hyperMultiply(d, -hyperSquare(held));
                break;
            default: d = hyperMultiply(hyperFunction(function, s[i], {shape.exponent.x, shape.exponent.y}), d); break;
            }
        }
        const Quad n = rule == Rule::HypercomplexSquare ? s[last] * (2.0 * scale) : s[last];
        return {d.x * n.x + d.y * n.y + d.z * n.z + d.w * n.w, -d.y * n.x + d.x * n.y - d.w * n.z + d.z * n.w,
                -d.z * n.x - d.w * n.y + d.x * n.z + d.y * n.w};
    }

    // Iterates from p and gives in `distance` a step that cannot overshoot the set (by the
    // estimate), or 1/precision; whether p is inside.
    bool iterateWithDistance(const glm::dvec3& p, const glm::dvec3& direction, double& distance,
                             std::vector<Quad>& s) const {
        double n = 0;
        const int escaped = iterate(p, s, n);
        distance = step;
        if (escaped == 0) return true;
        if (quaternion()) {
            // |q_n| log|q_n|^2 / |q_n'|, with the derivative the product of the orbit's points.
            const int power = rule == Rule::QuaternionSquare ? 2 : 3;
            Quad q = s[0];
            double k = 1.0 / power;
            for (int j = 1; j < escaped; ++j) {
                const Quad& o = s[j];
                // One product, summed in the order each of POV-Ray's rules sums it.
                if (rule == Rule::QuaternionSquare)
                    q = {q.x * o.x - q.y * o.y - q.z * o.z - q.w * o.w, q.x * o.y + q.y * o.x + q.w * o.z - q.z * o.w,
                         q.x * o.z + q.z * o.x + q.y * o.w - q.w * o.y, q.x * o.w + q.w * o.x + q.z * o.y - q.y * o.z};
                else
                    q = {q.x * o.x - q.y * o.y - q.z * o.z - q.w * o.w, q.x * o.y + q.y * o.x - q.z * o.w + q.w * o.z,
                         q.x * o.z + q.y * o.w + q.z * o.x - q.w * o.y, q.x * o.w - q.y * o.z + q.z * o.y + q.w * o.x};
                k /= power;
            }
            distance = k * std::sqrt(n / (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w)) * std::log(n);
            return false;
        }
        // A Newton step on |q|^2 along the ray, trusted only where the slope falls steeply enough.
        double slope = glm::dot(normal(escaped - 1, s), direction);
        if (slope < -kSlopeTolerance) {
            slope = -2.0 * slope;
            if (n > step * slope && n < 30 * step * slope) distance = n / slope;
        }
        return false;
    }

    bool inside(const glm::dvec3& p, std::vector<Quad>& s) const {
        double n;
        return iterate(p, s, n) == 0;
    }
};

// The ray's span inside the sphere |p| < radius about the origin, as POV-Ray's sphere test has it.
bool clipToSphere(const glm::dvec3& o, const glm::dvec3& d, double radius2, double& near, double& far) {
    const double oc2 = glm::dot(o, o), closest = -glm::dot(o, d);
    if (oc2 >= radius2 && closest < 1e-10) return false;
    const double halfChord2 = radius2 - oc2 + closest * closest;
    if (halfChord2 <= 1e-10) return false;
    const double halfChord = std::sqrt(halfChord2);
    near = closest - halfChord;
    far = closest + halfChord;
    return true;
}

}  // namespace

double juliaBoundingRadius(const JuliaFractal& j) {
    if (j.algebra == JuliaAlgebra::Hypercomplex) return kHypercomplexRadius;
    // The tolerance keeps the sphere from vanishing for a zero parameter.
    return std::min(kLargestRadius, 1.0 + glm::length(j.parameter) + kMarchTolerance);
}

void juliaFractalHits(const JuliaFractal& shape, const Ray& ray, double minDistance, double maxDistance,
                      std::vector<LocalHit>& hits) {
    const double length2 = glm::dot(ray.direction, ray.direction);
    if (length2 == 0) return;
    const double scale = length2 == 1.0 ? 1.0 : 1.0 / std::sqrt(length2);
    const glm::dvec3 d = ray.direction * scale;
    const Julia julia(shape);
    const double radius = juliaBoundingRadius(shape);
    double depth, depthMax;
    if (!clipToSphere(ray.origin, d, radius * radius, depth, depthMax) || depthMax < kMarchTolerance) return;
    depth = std::max(depth, kMarchTolerance);
    std::vector<Quad>& s = orbit(shape.maxIteration);

    glm::dvec3 next = ray.origin + d * depth;
    double dist, distNext = 0;
    bool currentInside = julia.iterateWithDistance(next, d, dist, s);
    if (currentInside) {
        // A ray starting inside (a shadow ray from the surface) steps off it first.
        next += (2.0 * kMarchTolerance) * d;
        depth += 2.0 * kMarchTolerance;
        if (depth > depthMax) return;
        currentInside = julia.iterateWithDistance(next, d, dist, s);
    }
    glm::dvec3 point = next;
    bool nextInside = currentInside, lastInside = false;
    while (depth < depthMax) {
        // March until the side changes, `point` trailing one step behind.
        for (;;) {
            dist = std::max(dist, julia.step);
            depth += dist;
            if (depth > depthMax) return;
            point = next;
            next += dist * d;
            nextInside = julia.iterateWithDistance(next, d, distNext, s);
            if (nextInside != currentInside) {
                depth -= dist;
                break;
            }
            dist = distNext;
        }
        // Bisect the step, keeping `point` on the side the ray came from.
        while (dist > kMarchTolerance) {
            dist *= 0.5;
            const glm::dvec3 middle = point + dist * d;
            lastInside = julia.inside(middle, s);
            if (lastInside == currentInside) {
                point = middle;
                depth += dist;
                if (depth > depthMax) return;
            }
        }
        // The normal comes from the orbit of the point just inside.
        if (!currentInside) {
            point += dist * d;
            depth += dist;
            julia.inside(point, s);
        } else if (lastInside != currentInside) {
            julia.inside(point, s);
        }
        const double distance = depth * scale;
        if (distance > minDistance && distance < maxDistance)
            hits.push_back({distance, julia.normal(shape.maxIteration, s)});
        point = next;
        dist = distNext;
        currentInside = nextInside;
    }
}

bool juliaFractalInside(const JuliaFractal& shape, const glm::dvec3& p) {
    return Julia(shape).inside(p, orbit(shape.maxIteration));
}

}  // namespace povtrace
