#pragma once
// The geometric primitives of POV-Ray 3.7, as plain data: what the scene says, with POV-Ray's defaults.
// Shapes are in their own space; the object's transformation (SceneObject) places them. The big ones
// (meshes, blobs, height fields, text, the function-defined shapes) have headers of their own.
//
// Which shapes the renderer draws is its business: the parser reports the others as not rendered.

#include "scene/blob.h"
#include "scene/height_field.h"
#include "scene/implicit.h"
#include "scene/light.h"
#include "scene/mesh.h"
#include "scene/text.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <string>
#include <variant>
#include <vector>

namespace povtrace {

struct SceneObject;

struct Sphere {
    glm::dvec3 center{0.0};
    double radius = 1.0;
};

// The points p with dot(p, normal) = distance; the inside is where dot(p, normal) < distance.
struct Plane {
    glm::dvec3 normal{0, 1, 0};
    double distance = 0.0;
};

// Axis-aligned, corners ordered so that minimum <= maximum in each axis (POV-Ray swaps them).
struct Box {
    glm::dvec3 minimum{-1.0};
    glm::dvec3 maximum{1.0};
};

struct Cylinder {
    glm::dvec3 base{0.0};
    glm::dvec3 cap{0, 1, 0};
    double radius = 1.0;
    bool open = false;  // no end caps: a tube
};

struct Cone {
    glm::dvec3 base{0.0};
    double baseRadius = 1.0;
    glm::dvec3 cap{0, 1, 0};
    double capRadius = 0.0;
    bool open = false;
};

// A flat ring in the plane through `center` across `normal` (unit length), from holeRadius to radius.
struct Disc {
    glm::dvec3 center{0.0};
    glm::dvec3 normal{0, 1, 0};
    double radius = 1.0;
    double holeRadius = 0.0;
};

// About the y axis, centred at the origin.
struct Torus {
    double majorRadius = 1.0;
    double minorRadius = 0.5;
    bool sturm = false;
};

struct Triangle {
    std::array<glm::dvec3, 3> corners{};
};

// Normals given at each corner, interpolated across.
struct SmoothTriangle {
    std::array<glm::dvec3, 3> corners{};
    std::array<glm::dvec3, 3> normals{};
};

// A flat polygon; several closed loops in one list make holes, as POV-Ray reads them. The parser has
// closed the outline (POV-Ray adds the first point again when the scene does not).
struct Polygon {
    std::vector<glm::dvec3> points;
};

// The spline kinds of prism and lathe. Their meaning of the point list follows the manual.
enum class OutlineSpline { Linear, Quadratic, Cubic, Bezier };

// An extruded outline in the x-z plane (points are <x, z>), from height1 to height2 along y
// (height1 <= height2: the parser swaps them, as POV-Ray does).
struct Prism {
    OutlineSpline spline = OutlineSpline::Linear;
    bool conicSweep = false;  // conic_sweep: scaled toward the origin; linear_sweep otherwise
    double height1 = 0.0;
    double height2 = 1.0;
    std::vector<glm::dvec2> points;
    bool open = false;
    bool sturm = false;
    // A quadratic, cubic or Bezier outline that does not close: POV-Ray ignores the prism (no
    // hits), though inside() still answers.
    bool unclosed = false;
};

// A curve of <radius, y> points turned about the y axis.
struct Lathe {
    OutlineSpline spline = OutlineSpline::Linear;
    std::vector<glm::dvec2> points;
    bool sturm = false;
};

// Surface of revolution: radius as a cubic spline of y through <radius, y> points (first and last guide).
struct Sor {
    std::vector<glm::dvec2> points;
    bool open = false;
    bool sturm = false;
};

// |x|^(2/e) + |y|^(2/e) ^ (e/n) + |z|^(2/n) = 1, POV-Ray's <e, n>.
struct Superellipsoid {
    double eastWest = 1.0;
    double northSouth = 1.0;
};

// A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0.
struct Quadric {
    glm::dvec3 squares{0.0};  // A, B, C
    glm::dvec3 mixed{0.0};    // D (xy), E (xz), F (yz)
    glm::dvec3 linear{0.0};   // G, H, I
    double constant = 0.0;    // J
};

// poly, cubic, quartic and polynomial: a polynomial of x, y, z of order 2 to 35 set to zero.
// coefficients are in POV-Ray's order: the terms x^i y^j z^k with i + j + k <= order, sorted by
// falling i, then j, then k (x^4, x^3 y, x^3 z, x^3, x^2 y^2, ...) — (order+1)(order+2)(order+3)/6
// of them.
struct Polynomial {
    int order = 2;
    std::vector<double> coefficients;
    bool sturm = false;
};

// 16 control points, row by row (u across, v down).
struct BicubicPatch {
    int type = 0;  // 0: tessellated on the fly; 1: tessellated once
    double flatness = 0.0;
    int uSteps = 0;
    int vSteps = 0;
    double accuracy = 0.01;
    // uv_vectors: the texture coordinates of the four corners.
    std::array<glm::dvec2, 4> uvCorners{glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(1, 1), glm::dvec2(0, 1)};
    std::array<glm::dvec3, 16> points{};
};

// Two spheres of the given radii, one above the other on the y axis, joined smoothly.
struct Ovus {
    double bottomRadius = 1.0;
    double topRadius = 0.5;
};

// A chain of spheres swept along a spline.
enum class SweepKind { Linear, BSpline, CubicSpline };
struct SphereSweep {
    struct Sphere {
        glm::dvec3 center{0.0};
        double radius = 0.0;
    };
    SweepKind kind = SweepKind::Linear;
    std::vector<Sphere> spheres;
    double tolerance = 1e-6;  // depth tolerance of the intersection test
};

// union, merge, intersection, difference. A union's children are drawn as they are; the others need
// each child's inside, which the renderer does not have yet. light_group is a union of its own kind.
enum class CsgKind { Union, Merge, Intersection, Difference };

// What the geometry works out once about a CSG's child, so that rays need not (geometry/csg_child_boxes.h).
struct CsgChildBox {
    // In the CSG's own space, rounded outwards: every hit of the child lies within. Only where `bounded`:
    // a child the box cannot hold (unbounded, inverse, shapes whose hits it may not hold) is always tested.
    glm::dvec3 minimum{0.0};
    glm::dvec3 maximum{0.0};
    bool bounded = false;
    bool closedSolid = false;  // its inside changes only where a ray crosses one of its hits
};

struct Csg {
    CsgKind kind = CsgKind::Union;
    std::vector<SceneObject> children;
    // Light sources written among the children, in the CSG's own space. When a CSG is put in the scene,
    // the parser moves its lights (and its children's) into the scene's, placed as the CSG is; only a
    // light group keeps its own, which light its children alone.
    std::vector<LightSource> lights;
    bool lightGroup = false;
    bool globalLights = false;  // light_group's global_lights: the scene's lights reach its children too
    bool splitUnion = true;  // split_union off: a union drawn as one object (for photons)
    // One per child once the object is placed in the scene; empty (every child tested) until then.
    std::vector<CsgChildBox> childBoxes;
};

using Shape = std::variant<Sphere, Plane, Csg, Box, Cylinder, Cone, Disc, Torus, Triangle, SmoothTriangle, Polygon,
                           Prism, Lathe, Sor, Superellipsoid, Blob, Quadric, Polynomial, BicubicPatch, Ovus,
                           HeightField, Text, Mesh, SphereSweep, Isosurface, Parametric, JuliaFractal>;

// The shape's keyword, for messages ("box is not rendered yet").
std::string shapeName(const Shape& shape);

}  // namespace povtrace
