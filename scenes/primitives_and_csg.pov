// The flat-sided and turned primitives and CSG: box, cylinder, cone, disc, torus, triangle,
// reference: --tolerance 0.0045 --max-fraction 0.0002
// a difference and an intersection, under two lights with shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 3.2, -7.5>
  look_at  <0, 0.7, 0>
  right    x*image_width/image_height
  angle    55
}

light_source { <-6, 9, -7> color rgb <1, 0.96, 0.9> }
light_source { < 7, 5, -3> color rgb 0.35 }

background { color rgb <0.55, 0.7, 0.9> }

plane { y, 0 pigment { color rgb <0.75, 0.72, 0.66> } }

box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate 25*y translate <-2.6, 0, 0.8> pigment { rgb <0.8, 0.3, 0.2> } }
cylinder { <0, 0, 0>, <0, 1.4, 0>, 0.45 translate <-1.1, 0, 1.6> pigment { rgb <0.2, 0.6, 0.3> } }
cone { <0, 0, 0>, 0.6, <0, 1.3, 0>, 0.1 translate <0.4, 0, 1.9> pigment { rgb <0.3, 0.4, 0.8> } }
disc { <0, 0.01, 0>, <0.3, 1, -0.2>, 0.6, 0.25 translate <-0.6, 0, -1.2> pigment { rgb <0.9, 0.8, 0.2> } }
torus { 0.55, 0.18 rotate <70, 0, 20> translate <1.9, 0.75, 0.6> pigment { rgb <0.8, 0.4, 0.7> } }
triangle { <1.2, 0, -1.6>, <2.6, 0, -1.2>, <1.9, 1.3, -0.9> pigment { rgb <0.4, 0.8, 0.8> } }
difference {
  box { -0.5, 0.5 }
  sphere { 0, 0.65 }
  rotate <20, 35, 0>
  translate <0.7, 0.55, -0.2>
  pigment { rgb <0.9, 0.6, 0.3> }
}
intersection {
  sphere { <-0.25, 0, 0>, 0.5 }
  sphere { <0.25, 0, 0>, 0.5 }
  translate <-2.2, 0.5, -1.0>
  pigment { rgb <0.6, 0.6, 0.9> }
}
