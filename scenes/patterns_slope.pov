#version 3.7;
global_settings { assumed_gamma 1 }

// slope and aoi read the surface: its normal (slope), with the height (altitude), toward a point
// (point_at), and the angle to the eye ray (aoi); in a pigment and in a (scaled) texture map, whose
// entries are lit from the hit, not from the point in the map's space, and bend their normals in the
// map's space. A pigment's transformation leaves the slope's direction alone.
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb <0.8, 0.8, 0.75> rgb <0.4, 0.45, 0.5> } }

sphere { <-2.2, 1, 0>, 1
  pigment { slope y color_map { [0 rgb <0.1, 0.2, 0.8>] [0.5 rgb <0.2, 0.8, 0.2>] [1 rgb <1, 1, 1>] } rotate 70*z }
  finish { diffuse 0.8 ambient 0.1 }
}
sphere { <0, 1, 0>, 1
  pigment { slope { <0.3, 1, -0.2>, 0.4, 0.9 altitude y, 0.2, 1.8 }
            color_map { [0 rgb <0.5, 0.3, 0.1>] [0.6 rgb <0.3, 0.6, 0.2>] [1 rgb 1] } }
  finish { diffuse 0.8 ambient 0.1 }
}
torus { 0.7, 0.3 rotate -60*x translate <2.2, 1, 0>
  texture { slope { point_at <6, 6, -6> } texture_map {
    [0.5 pigment { rgb <0.8, 0.1, 0.1> } ]
    [0.7 pigment { rgb <1, 0.9, 0.2> } normal { bumps 0.6 scale 0.15 } finish { phong 0.6 } ] }
    scale <3, 1.5, 2> rotate 20*z }
}
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> rotate 35*y translate <-0.8, 0, -2.2>
  pigment { aoi color_map { [0.5 rgb <0, 0.3, 0.9>] [1 rgb <1, 0.8, 0.2>] } }
}
sphere { <1.1, 0.5, -2.2>, 0.5
  pigment { aoi color_map { [0.5 rgb 0] [0.75 rgb <0.9, 0.1, 0.5>] [1 rgb 1] } }
}
