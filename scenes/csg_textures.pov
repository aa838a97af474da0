// Textures through CSG other than union: a difference's texture on the box, while the faces cut by
// the subtracted sphere wear the sphere's own red; an intersection whose one child has its own
// yellow and the other takes the intersection's blue; a merge with one texture for all.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -7.5> look_at <0, 0.8, 0> angle 45 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb <0.25, 0.25, 0.3> }
background { color rgb <0.5, 0.6, 0.75> }
plane { y, 0 pigment { color rgb <0.8, 0.78, 0.7> } }
difference {
  box { -0.7, 0.7 }
  sphere { 0, 0.9 pigment { color rgb <0.9, 0.2, 0.1> } }
  rotate <0, 30, 0>
  translate <-1.8, 0.7, 0.5>
  texture { pigment { color rgb <0.1, 0.6, 0.6> } finish { diffuse 0.8 } }
}
intersection {
  sphere { <-0.35, 0, 0>, 0.8 }
  sphere { < 0.35, 0, 0>, 0.8 pigment { color rgb <0.9, 0.8, 0.2> } }
  rotate <0, -20, 0>
  translate <0.4, 0.7, 0.3>
  pigment { color rgb <0.3, 0.4, 0.9> }
}
merge {
  sphere { <0, 0.5, 0>, 0.5 }
  cylinder { <0, 0, 0>, <0, 1.5, 0>, 0.2 }
  translate <2.3, 0, 0.6>
  pigment { color rgb <0.8, 0.3, 0.7> }
}
