#pragma once
// mesh and mesh2: many triangles sharing vertices, normals, uv coordinates and textures.
// Both keywords give the same model; a mesh's triangles are collected into the same tables.
// The tables are shared between copies of a declared mesh, as in POV-Ray.

#include "scene/texture.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace povtrace {

class KdTree;  // geometry/kd_tree.h

struct MeshTriangle {
    std::array<int, 3> vertices{};
    std::array<int, 3> normals{-1, -1, -1};  // -1: flat, the triangle's own normal
    std::array<int, 3> uvs{-1, -1, -1};      // -1: no uv coordinates given
    // Indices into MeshData::textures: one for the triangle, or three (interpolated across it).
    // -1: the mesh's own texture.
    std::array<int, 3> textures{-1, -1, -1};
    bool smooth() const { return normals[0] >= 0; }
    bool interpolatesTextures() const { return textures[1] >= 0; }
};

struct MeshData {
    std::vector<glm::dvec3> vertices;
    std::vector<glm::dvec3> normals;
    std::vector<glm::dvec2> uvs;
    std::vector<Texture> textures;
    std::vector<MeshTriangle> triangles;
    // The triangles' kd-tree, built by the geometry module once the mesh is read (none for a mesh of
    // a few triangles, which are simply all tested). Copies of a declared mesh share it.
    std::shared_ptr<const KdTree> triangleTree;
};

struct Mesh {
    std::shared_ptr<const MeshData> data = std::make_shared<MeshData>();
    // Where set, the mesh is a closed solid: a point is inside when a ray along this direction crosses
    // its surface an odd number of times.
    std::optional<glm::dvec3> insideVector;
    bool hierarchy = true;
    bool fromMesh2 = false;  // written as mesh2 (only for messages)
};

}  // namespace povtrace
