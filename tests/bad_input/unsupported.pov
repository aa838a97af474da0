camera { location <0, 0, -3> look_at <0, 0, 0> }
sphere { <0, 0, 0>, 1 pigment { color rgb 1 } }
sphere_sweep { linear_spline 2, <0, 0, 0>, 0.1, <1, 1, 1>, 0.1 }
