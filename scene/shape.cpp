#include "scene/shape.h"

#include "scene/scene.h"

namespace povtrace {

std::string shapeName(const Shape& shape) {
    struct Name {
        std::string operator()(const Sphere&) const { return "sphere"; }
        std::string operator()(const Plane&) const { return "plane"; }
        std::string operator()(const Csg& csg) const {
            static constexpr const char* names[] = {"union", "merge", "intersection", "difference"};
            return names[int(csg.kind)];
        }
        std::string operator()(const Box&) const { return "box"; }
        std::string operator()(const Cylinder&) const { return "cylinder"; }
        std::string operator()(const Cone&) const { return "cone"; }
        std::string operator()(const Disc&) const { return "disc"; }
        std::string operator()(const Torus&) const { return "torus"; }
        std::string operator()(const Triangle&) const { return "triangle"; }
        std::string operator()(const SmoothTriangle&) const { return "smooth_triangle"; }
        std::string operator()(const Polygon&) const { return "polygon"; }
        std::string operator()(const Prism&) const { return "prism"; }
        std::string operator()(const Lathe&) const { return "lathe"; }
        std::string operator()(const Sor&) const { return "sor"; }
        std::string operator()(const Superellipsoid&) const { return "superellipsoid"; }
        std::string operator()(const Blob&) const { return "blob"; }
        std::string operator()(const Quadric&) const { return "quadric"; }
        std::string operator()(const Polynomial& p) const {
            return p.order == 3 ? "cubic" : p.order == 4 ? "quartic" : "poly";
        }
        std::string operator()(const BicubicPatch&) const { return "bicubic_patch"; }
        std::string operator()(const Ovus&) const { return "ovus"; }
        std::string operator()(const HeightField&) const { return "height_field"; }
        std::string operator()(const Text&) const { return "text"; }
        std::string operator()(const Mesh& mesh) const { return mesh.fromMesh2 ? "mesh2" : "mesh"; }
        std::string operator()(const SphereSweep&) const { return "sphere_sweep"; }
        std::string operator()(const Isosurface&) const { return "isosurface"; }
        std::string operator()(const Parametric&) const { return "parametric"; }
        std::string operator()(const JuliaFractal&) const { return "julia_fractal"; }
    };
    return std::visit(Name{}, shape);
}

}  // namespace povtrace
