#version 3.7;
// A color_map belongs to pigments (and densities); in a normal it is an error.
#declare N = normal { bumps 0.5 color_map { [0 rgb 0] [1 rgb 1] } }  // expect error: 3:33 pigment
