// Ovus eggs: the usual one, one with the top sphere larger, one with equal radii tilted, and one cut
// by a box to show its inside, all casting shadows.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -9> look_at <0, 0.9, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.5 } }
#declare Tex = texture { pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.6 } }
ovus { 1, 0.5 texture { Tex } translate <-2.6, 1, 0> }
ovus { 0.6, 1.0 texture { pigment { color rgb <0.3, 0.7, 1> } finish { specular 0.4 } } translate <0, 0.6, 0.5> }
ovus { 0.8, 0.8 texture { Tex } rotate <0, 0, 30> translate <2.5, 1.2, 0> }
difference {
  ovus { 1, 0.6 }
  box { <-2, -2, -2>, <2, 2, 0> }
  texture { pigment { color rgb <0.4, 0.9, 0.4> } }
  rotate <0, -30, 0> scale 0.7 translate <-0.6, 0.7, -2.5>
}
