// Pigment patterns: a checkered floor, a gradient wall through a colour map, spheres in hexagon and
// brick, and a pigment list inside a checker; transformations move patterns with their objects.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.85>, color rgb <0.2, 0.3, 0.5> scale 0.75 } }
plane { z, 3
  pigment {
    gradient x
    color_map { [0 rgb <1, 0.2, 0.1>] [0.3 rgb <1, 0.9, 0.2>] [0.5, rgb <0.1, 0.6, 0.2>] [0.5 0.8 color rgb 0.1 color rgb <0.3, 0.3, 1>] }
    scale 2 translate 0.5*x
  }
}
sphere { <-2, 0.8, 0>, 0.8 pigment { hexagon scale 0.2 rotate <90, 0, 0> } }
sphere { <0, 0.8, 0>, 0.8 pigment { brick color rgb 0.8, color rgb <0.7, 0.2, 0.1> brick_size <0.5, 0.2, 0.3> mortar 0.04 } }
sphere { 0, 0.8
  pigment { checker pigment { gradient y color_map { [0 rgb 1] [1 rgb <0, 0, 1>] } } pigment { rgb <1, 0.5, 0> } scale 0.4 }
  rotate <0, 30, 0> translate <2, 0.8, 0>
}
