// Bicubic patches: a saddle subdivided by steps alone (type 0), a wave subdivided to flatness
// (type 1) and moved, and a bump scaled unevenly whose flatness is measured as it is drawn, its
// coarse triangles showing; all casting shadows.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.5 } }
#declare Tex = texture { pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.6 } }
bicubic_patch { type 0 u_steps 3 v_steps 3
  <0, 0, 0>, <1, 1, 0>, <2, 1, 0>, <3, 0, 0>,
  <0, 1, 1>, <1, 0, 1>, <2, 0, 1>, <3, 1, 1>,
  <0, 1, 2>, <1, 0, 2>, <2, 0, 2>, <3, 1, 2>,
  <0, 0, 3>, <1, 1, 3>, <2, 1, 3>, <3, 0, 3>
  texture { Tex } translate <-4, 0.3, -1>
}
bicubic_patch { type 1 flatness 0.05 u_steps 4 v_steps 4
  <0, 0, 0>, <1, 2, 0>, <2, -1, 0>, <3, 1, 0>,
  <0, 1, 1>, <1, 2, 1>, <2, 0, 1>, <3, 0, 1>,
  <0, 0, 2>, <1, 1, 2>, <2, 2, 2>, <3, 1, 2>,
  <0, 1, 3>, <1, 0, 3>, <2, 1, 3>, <3, 2, 3>
  texture { pigment { checker color rgb <0.3, 0.7, 1> color rgb 1 scale 0.5 } finish { specular 0.4 } }
  rotate <-30, 20, 0> translate <0.2, 0.5, 0>
}
bicubic_patch { type 1 flatness 0.8 u_steps 4 v_steps 4
  <0, 0, 0>, <0.5, 0, 0>, <1, 0, 0>, <1.5, 0, 0>,
  <0, 0, 0.5>, <0.5, 1.5, 0.5>, <1, 1.5, 0.5>, <1.5, 0, 0.5>,
  <0, 0, 1>, <0.5, 1.5, 1>, <1, 1.5, 1>, <1.5, 0, 1>,
  <0, 0, 1.5>, <0.5, 0, 1.5>, <1, 0, 1.5>, <1.5, 0, 1.5>
  texture { Tex } scale <2, 1.5, 2> translate <0.8, 0.01, -3.6>
}
