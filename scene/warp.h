#pragma once
// What moves a pattern's points before the pattern is looked up: transformations and warps, in the
// order the scene gives them, and the classic turbulence of turbulence/octaves/omega/lambda.
//
// POV-Ray keeps them in one chain. Looking a point up undoes the last one written first: the newest
// warp or transformation, then the older ones, and the classic turbulence last of all, whatever its
// place in the text (it always belongs to the pattern's own space).

#include "scene/transform.h"

#include <glm/vec3.hpp>

#include <optional>
#include <variant>
#include <vector>

namespace povtrace {

// turbulence V [octaves N] [omega F] [lambda F]; POV-Ray's defaults.
struct Turbulence {
    glm::dvec3 amount{0.0};
    int octaves = 6;  // clamped to 1..10 as POV-Ray does
    double omega = 0.5;
    double lambda = 2.0;
};

// Consecutive transformations are one warp, as in POV-Ray.
struct TransformWarp {
    Transform transform;
};

// warp { turbulence ... }
struct TurbulenceWarp {
    Turbulence turbulence;
};

// warp { repeat V [offset V] [flip V] }: repeats along the one axis V names, every |V| units.
struct RepeatWarp {
    int axis = 0;
    double width = 0.0;
    glm::dvec3 offset{0.0};
    glm::dvec3 flip{1.0};  // -1 where the scene flips that axis
};

// warp { black_hole <C>, R [strength F] [falloff F] [inverse] [type N] [repeat V] [turbulence V] }
struct BlackHoleWarp {
    glm::dvec3 center{0.0};
    double radius = 1.0;
    double strength = 1.0;
    double falloff = 2.0;
    bool inverse = false;
    int type = 0;
    std::optional<glm::dvec3> repeat;
    std::optional<glm::dvec3> uncertainty;  // `turbulence` inside the black hole
};

// warp { cylindrical | spherical | toroidal [orientation V] [dist_exp F] [major_radius F] }
struct MappingWarp {
    enum class Kind { Cylindrical, Spherical, Toroidal };
    Kind kind = Kind::Cylindrical;
    glm::dvec3 orientation{0, 0, 1};
    double distanceExponent = 0.0;
    double majorRadius = 1.0;  // toroidal
};

// warp { planar [V, offset] }
struct PlanarWarp {
    glm::dvec3 orientation{0, 0, 1};
    double offset = 0.0;
};

// warp { cubic }
struct CubicWarp {};

using Warp = std::variant<TransformWarp, TurbulenceWarp, RepeatWarp, BlackHoleWarp, MappingWarp, PlanarWarp, CubicWarp>;

struct WarpChain {
    std::vector<Warp> warps;               // in the order written
    std::optional<Turbulence> turbulence;  // the classic one

    // Moves the pattern by `step`, after everything before it.
    void transform(const Transform& step) {
        if (!warps.empty()) {
            if (auto* last = std::get_if<TransformWarp>(&warps.back())) {
                last->transform = last->transform.then(step);
                return;
            }
        }
        warps.push_back(TransformWarp{step});
    }
};

}  // namespace povtrace
