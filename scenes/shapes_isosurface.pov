// Isosurfaces: a wavy sphere written as a function body in a box that cuts it (the closed
// container shows the cut faces), a torus from functions.inc's internal functions in an open sphere
// container, and a rounded box given by a declared function, moved and turned.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "functions.inc"
camera { location <0, 3, -7.5> look_at <0, 0.8, 0> angle 45 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb <0.25, 0.25, 0.3> }
background { color rgb <0.5, 0.6, 0.75> }
plane { y, 0 pigment { color rgb <0.8, 0.78, 0.7> } }

isosurface {
  function { x*x + y*y + z*z - 0.81 + 0.1 * sin(6 * x) * sin(6 * y) }
  contained_by { box { <-0.95, -0.95, -0.45>, <0.95, 0.6, 0.95> } }
  max_gradient 3
  rotate <0, 20, 0>
  translate <-2, 0.95, 0.4>
  pigment { color rgb <0.9, 0.3, 0.15> }
}

isosurface {
  function { f_torus(x, y, z, 0.6, 0.25) }
  contained_by { sphere { 0, 0.9 } }
  open
  rotate <-60, 0, 0>
  translate <0, 0.9, 0>
  pigment { color rgb <0.2, 0.6, 0.8> }
  finish { specular 0.4 }
}

#declare RoundBox = function { f_rounded_box(x, y, z, 0.2, 0.6, 0.5, 0.6) }
isosurface {
  function { RoundBox(x, y, z) }
  contained_by { box { -0.7, 0.7 } }
  accuracy 0.0005
  rotate <0, 30, 0>
  translate <2, 0.5, 0.6>
  pigment { color rgb <0.5, 0.8, 0.3> }
}
