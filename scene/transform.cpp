#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace povtrace {

Transform Transform::translation(const glm::dvec3& offset) {
    return {glm::translate(glm::dmat4(1.0), offset), glm::translate(glm::dmat4(1.0), -offset)};
}

Transform Transform::scaling(const glm::dvec3& factors) {
    return {glm::scale(glm::dmat4(1.0), factors), glm::scale(glm::dmat4(1.0), 1.0 / factors)};
}

Transform Transform::rotation(const glm::dvec3& degrees) {
    // POV-Ray's rotations look clockwise along each axis from its positive end (a left-handed
    // system); with column vectors that is the usual right-handed matrix of the same angle.
    Transform result;
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int i = 0; i < 3; ++i) {
        if (degrees[i] == 0.0) continue;
        const double radians = degrees[i] * M_PI / 180.0;
        const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), radians, axes[i]);
        result = result.then({r, glm::transpose(r)});
    }
    return result;
}

Transform Transform::fromPovrayMatrix(const std::array<double, 12>& m) {
    // POV-Ray multiplies row vectors: p' = p * M, with the translation in the fourth row. The column
    // vector form is the transpose.
    glm::dmat4 matrix(1.0);
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 3; ++column) matrix[row][column] = m[row * 3 + column];
    return {matrix, glm::inverse(matrix)};
}

}  // namespace povtrace
