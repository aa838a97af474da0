#pragma once
// An affine transformation and its inverse, kept together: shapes are intersected in their own space
// through the inverse, and their normals carried back through its transpose.
//
// POV-Ray composes transformations in the order written, each applied after the ones before:
// `scale 2 translate x` first doubles, then moves. Points are column vectors here, so the matrix of
// "a, then b" is B * A.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>

namespace povtrace {

struct Transform {
    glm::dmat4 matrix{1.0};
    glm::dmat4 inverse{1.0};

    Transform() = default;
    Transform(const glm::dmat4& forward, const glm::dmat4& backward)
        : matrix(forward), inverse(backward), identity_(forward == glm::dmat4(1.0)) {}

    static Transform translation(const glm::dvec3& offset);
    static Transform scaling(const glm::dvec3& factors);
    // Degrees about x, then y, then z, as POV-Ray's `rotate <x, y, z>`.
    static Transform rotation(const glm::dvec3& degrees);
    // POV-Ray's `matrix <a,b,c, d,e,f, g,h,i, tx,ty,tz>`: rows of a matrix that multiplies row vectors.
    static Transform fromPovrayMatrix(const std::array<double, 12>& m);

    // This transformation, followed by `next`.
    Transform then(const Transform& next) const { return {next.matrix * matrix, inverse * next.inverse}; }
    Transform inverted() const { return {inverse, matrix}; }
    // Known when made: every ray-object test asks.
    bool isIdentity() const { return identity_; }

    glm::dvec3 point(const glm::dvec3& p) const { return glm::dvec3(matrix * glm::dvec4(p, 1.0)); }
    glm::dvec3 direction(const glm::dvec3& d) const { return glm::dvec3(matrix * glm::dvec4(d, 0.0)); }
    glm::dvec3 inversePoint(const glm::dvec3& p) const { return glm::dvec3(inverse * glm::dvec4(p, 1.0)); }
    glm::dvec3 inverseDirection(const glm::dvec3& d) const { return glm::dvec3(inverse * glm::dvec4(d, 0.0)); }
    // An object-space normal carried to world space (not normalised).
    glm::dvec3 normal(const glm::dvec3& n) const {
        return glm::dvec3(glm::transpose(inverse) * glm::dvec4(n, 0.0));
    }

private:
    bool identity_ = true;
};

}  // namespace povtrace
