camera { location <0, 0, -3> look_at <0, 0, 0> }
#declare Ball = sphere { <0, 0, 0>, 1 pigment { color rgb 1 } }
#declare Hit = vturbulence(2, 0.5, 6, <0, 2, 0>);
