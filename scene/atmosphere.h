#pragma once
// What lies between and beyond the objects: fogs, rainbows and the sky sphere, as POV-Ray 3.7 leaves
// them after parsing, with its defaults. (Media that fill the whole scene are Scene::atmosphere.)
//
// Where POV-Ray derives values while it parses (a rainbow's angles in radians, its up vector made
// perpendicular to its direction), these hold the derived values: what the renderer needs.

#include "scene/color.h"
#include "scene/pigment.h"
#include "scene/transform.h"
#include "scene/warp.h"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace povtrace {

// fog { [fog_type N] [distance F] [COLOR] [fog_offset F] [fog_alt F] [turb_depth F] [up V]
//       [turbulence V] [octaves N] [omega F] [lambda F] [TRANSFORMATION...] }
struct Fog {
    // 1: constant fog. 2: ground fog, full below fog_offset and thinning out above it (measured
    // along `up`) over a height of fog_alt. POV-Ray warns of other types and draws them as type 1.
    int type = 1;
    double distance = 0.0;  // the depth at which the fog lets e^-1 of the light through; 0: no fog
    Color color;            // filter tints what shows through; transmit is the least that does
    // turbulence, octaves, omega or lambda give the fog a turbulence (its amount <0,0,0> until
    // `turbulence` sets one).
    std::optional<Turbulence> turbulence;
    double turbulenceDepth = 0.5;  // turb_depth: how far turbulence thins the fog
    double offset = 0.0;           // fog_offset
    double altitude = 0.0;         // fog_alt
    glm::dvec3 up{0, 1, 0};        // unit; rotate, scale, matrix and transform turn it (translate warns)
};

// rainbow { direction V angle F width F [distance F] [jitter F] [up V] [arc_angle F]
//           [falloff_angle F] [color_map { }] }
struct Rainbow {
    // Radians from `direction` to where the colour map's 0 lies: angle - width / 2 as written.
    double angle = 0.0;
    double width = 0.0;          // radians over which the colour map goes from 0 to 1; 0: no rainbow
    double distance = 1.0e7;     // e^-1 of the rainbow is left at this depth (POV-Ray's MAX_DISTANCE)
    double jitter = 0.0;         // random spread of the map index
    // gradient x with the rainbow's color_map: its colour at <index, 0, 0>. None: no rainbow.
    std::optional<Pigment> pigment;
    glm::dvec3 direction{0, 0, 1};  // unit: the antisolar point
    glm::dvec3 up{0, 1, 0};         // unit, perpendicular to direction
    glm::dvec3 right{1, 0, 0};      // unit: up x direction
    // Half of arc_angle and of falloff_angle, in radians. Unset, both stay at POV-Ray's 180, not
    // converted: no arc at all; arc_angle alone sets the falloff angle to the same.
    double arcAngle = 180.0;
    double falloffAngle = 180.0;
    double falloffWidth = 0.0;  // arcAngle - falloffAngle
};

// sky_sphere { pigment { } ... [emission COLOR] [TRANSFORMATION...] }
struct SkySphere {
    // In the order written. The last lies in front: the sky shows it, and the earlier ones through
    // what it lets pass.
    std::vector<Pigment> pigments;
    glm::dvec3 emission{1.0};  // the sky's brightness, per channel
    // The pigments are looked up at the ray's direction carried through its inverse (as a point:
    // translate moves the sky too).
    Transform transform;
};

}  // namespace povtrace
