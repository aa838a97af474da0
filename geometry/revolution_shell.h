#pragma once
// The thick cylinders POV-Ray bounds each piece of a lathe's or a sor's outline by: a ring from
// one radius to another about the y axis, between two heights. A piece is tested only when the
// ray crosses its shell.

#include <glm/vec3.hpp>

namespace povtrace {

// The cylinder about the y axis that bounds a whole lathe or sor: -radius to radius across.
struct RevolutionExtent {
    double radius, low, high;
};

struct RevolutionShell {
    double innerRadius, outerRadius;  // as POV-Ray compares them: squared
    double low, high;                 // heights
};

// The shell from radius r1 to r2 (squared here, whatever their signs) and height h1 to h2.
inline RevolutionShell revolutionShell(double r1, double r2, double h1, double h2) { return {r1 * r1, r2 * r2, h1, h2}; }

// Whether the line p + k d (d of unit length) crosses the shell's faces somewhere ahead: POV-Ray
// collects the crossings of its two rings and two cylinders and tests the piece when there is an
// odd number of them, or an even number one of which lies ahead.
bool crossesShell(const RevolutionShell& shell, const glm::dvec3& p, const glm::dvec3& d);

}  // namespace povtrace
