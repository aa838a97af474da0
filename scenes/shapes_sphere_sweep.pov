// Sphere sweeps: a bent linear one with growing radii, a b_spline loop, a cubic_spline wave scaled
// unevenly, and one cut by a box to show its inside, all casting shadows.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3.5, -9> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.5 } }
#declare Tex = texture { pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.6 } }
sphere_sweep { linear_spline 4, <-1, 0.3, 0>, 0.2, <0, 1.5, 0>, 0.35, <1, 1.2, 0.5>, 0.25, <1.2, 0.3, 0>, 0.3
  texture { Tex } translate <-2.6, 0, 0.5>
}
sphere_sweep { b_spline 7, <0, 0.5, -1>, 0.2, <1, 0.8, 0>, 0.3, <0, 1.6, 1>, 0.25, <-1, 0.8, 0>, 0.3,
  <0, 0.5, -1>, 0.2, <1, 0.8, 0>, 0.3, <0, 1.6, 1>, 0.25
  texture { pigment { color rgb <0.3, 0.7, 1> } finish { specular 0.4 } } translate <0.3, 0, 1>
}
sphere_sweep { cubic_spline 6, <-1, 0.5, 0>, 0.1, <-0.5, 0.4, 0>, 0.2, <0, 1.2, 0>, 0.25, <0.5, 0.4, 0>, 0.2,
  <1, 1.0, 0>, 0.15, <1.5, 0.5, 0>, 0.1 tolerance 1e-4
  texture { Tex } scale <1, 1.2, 2> translate <2.6, 0, 0>
}
difference {
  sphere_sweep { linear_spline 2, <-0.8, 0.5, 0>, 0.5, <0.8, 0.5, 0>, 0.3 }
  box { <-2, -2, -2>, <0.2, 2, 0> }
  texture { pigment { color rgb <0.4, 0.9, 0.4> } }
  rotate <0, -30, 0> translate <-0.6, 0, -2.3>
}
