// tiles: a checker of two textures, each with its own finish or normal, on a plane and a sphere.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -4> look_at <0, 0, 0> }
light_source { <2, 5, -3> color rgb 1 }
plane { y, 0
  texture { tiles {
    texture { pigment { color rgb <1, 0.2, 0.2> } finish { phong 0.5 } }
    tile2
    texture { pigment { color rgb <0.2, 0.2, 1> } normal { bumps 0.5 scale 0.2 } }
  } scale 0.7 rotate y * 20 }
}
sphere { <0, 0.8, 0>, 0.8 texture { tiles { texture { pigment { color rgb 1 } } tile2 texture { pigment { color rgb <0.1, 0.6, 0.1> } } } scale 0.25 } }
