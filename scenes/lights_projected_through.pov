// Lights projected through objects: light reaches the floor only along rays that pass through the
// projecting object. A torus and a box with a window project a point light; a box just above the
// torus, between it and the light, casts no shadow (only what lies before the projector can); a
// see-through sphere below it tints the patch. A shadowless light projects through a sphere, and
// a small area light through a cylinder, its patch with soft edges.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 9, -9> look_at <0, 0, 0.5> angle 60 }
background { color rgb <0.1, 0.1, 0.15> }
plane { y, 0 pigment { color rgb 0.9 } }

#declare Ring = torus { 0.6, 0.25 translate <-2.5, 3, 0> }
#declare Window = difference {
  box { <-0.8, -0.8, -0.05>, <0.8, 0.8, 0.05> }
  box { <-0.4, -0.4, -1>, <0.4, 0.4, 1> }
  rotate x * 90 translate <2, 3, 1>
}
object { Ring pigment { color rgb <0.9, 0.6, 0.2> } }
box { <-3.4, 3.6, -0.2>, <-1.6, 3.9, 0.2> pigment { color rgb <0.3, 0.3, 0.9> } }
sphere { <2, 1.4, 1>, 0.5 pigment { color rgbf <0.2, 1, 0.3, 0.8> } }

light_source { <0, 8, 0> color rgb 1.2 projected_through { Ring } }
light_source { <0, 8, 0> color rgb 1.2 projected_through { Window } }
light_source { <0, 6, -4> color rgb 0.8 shadowless projected_through { sphere { <0, 3, -2>, 0.5 } } }
light_source {
  <-4, 7, -4> color rgb 0.7
  area_light <1, 0, 0>, <0, 0, 1>, 3, 3 adaptive 1
  projected_through { cylinder { <-3.2, 3.5, -3.2>, <-3.2, 3.6, -3.2>, 0.5 } }
}
