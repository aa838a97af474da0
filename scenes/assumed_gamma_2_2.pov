// #version 3.7 with assumed_gamma 2.2: colours are taken as gamma-encoded, the shading is done in
// that space, and POV-Ray's display/file gamma (sRGB) re-encodes the result; gamma-handling, on.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 3, -3> color rgb <0.3, 0.35, 0.5> }
background { color rgb <0.4, 0.55, 0.8> }
plane { y, 0 pigment { checker color rgb 0.8, color rgb 0.5 } }
sphere { <-1.5, 0.9, 0>, 0.9 pigment { color rgb <0.9, 0.4, 0.1> } }
sphere { < 0.8, 0.7, 0.3>, 0.7 pigment { color rgb <0.2, 0.5, 0.9> } finish { ambient 0.3 diffuse 0.5 } }
sphere { < 2.2, 0.4, -1>, 0.4 pigment { color rgb <0.5, 0.5, 0.5> } }
