// The algebraic surfaces: a quartic torus (Sturm sequences), a folium as a cubic clipped by a
// sphere, a teardrop poly of order 5 clipped by a box, a twin glob poly of order 6 and Steiner's
// quartic surface, with their bounds as POV-Ray's examples give them, under a light with shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#include "shapes.inc"
#include "shapesq.inc"

camera {
  location <0, 3, -7>
  look_at  <0, 0.6, 0>
  right    x*image_width/image_height
  angle    55
}

light_source { <-5, 9, -8> color rgb 1 }
light_source { < 6, 4, -2> color rgb 0.3 }

background { color rgb <0.5, 0.65, 0.85> }

plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.6 } }

#declare Shiny = finish { phong 0.8 phong_size 60 }

// Torus_40_12 solved by Sturm sequences: major radius sqrt(40), minor sqrt(12), scaled to 0.70, 0.38.
object { Torus_40_12
  sturm
  bounded_by { sphere { 0, 10 } }
  scale 0.11
  rotate -50*x
  translate <-2.7, 0.9, 0.9>
  pigment { rgb <0.9, 0.55, 0.1> }
  finish { Shiny }
}

// 2 x^2 - 3 x y^2 - 3 x z^2 + y^2 + z^2 = 0, written as a cubic.
cubic {
  < 0,  0, 0, 2, -3, 0, 0, -3, 0, 0,
    0,  0, 1, 0,  0, 0, 0,  1, 0, 0 >
  clipped_by { sphere { 0, 1.2 } }
  rotate <0, 40, 10>
  translate <-0.9, 1.2, -1.3>
  pigment { rgb <0.8, 0.2, 0.25> }
  finish { Shiny }
}

// Glob_5: y^2 + z^2 = 0.5 x^5 + 0.5 x^4, a teardrop for -1 <= x <= 0 and a horn beyond.
object { Glob_5
  clipped_by { box { <-1.2, -1, -1>, <0.6, 1, 1> } }
  bounded_by { clipped_by }
  rotate -90*z
  scale 1.3
  translate <1.1, 1.4, -0.4>
  pigment { rgb <0.3, 0.7, 0.35> }
  finish { Shiny }
}

// Twin_Glob: 4 x^6 - 4 x^4 + y^2 + z^2 = 0, two lobes along x.
object { Twin_Glob
  bounded_by { sphere { 0, 1.5 } }
  scale 0.9
  rotate <0, -30, 0>
  translate <2.4, 0.5, 1.4>
  pigment { rgb <0.35, 0.45, 0.9> }
  finish { Shiny }
}

// Steiner's Roman surface, x^2 y^2 + x^2 z^2 + y^2 z^2 + x y z = 0, within a sphere.
object { Steiner_Surface
  sturm
  clipped_by { sphere { 0, 0.6 } }
  scale 1.4
  rotate <30, 20, 0>
  translate <0.3, 1.0, 1.8>
  pigment { rgb <0.9, 0.85, 0.3> }
  finish { Shiny }
}
