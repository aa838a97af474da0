// Output with an alpha channel (+UA): where rays escape, a background colour with transmit 1 leaves
// the picture transparent (alpha 0); opaque objects and their shadows stay opaque. (A background
// without transmit would stay opaque even under +UA.)
// reference: +UA --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.8, 0> }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgbt <0.3, 0.4, 0.5, 1> }
box { <-3, -0.1, -1.5>, <3, 0, 1.5> pigment { color rgb <0.8, 0.75, 0.6> } }
sphere { <-1.4, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.3, 0.2> } }
sphere { < 1.2, 1.2, 0.8>, 0.6 pigment { color rgb <0.2, 0.5, 0.9> } }
torus { 0.5, 0.15 rotate <-60, 0, 0> translate <0.1, 0.6, -0.8> pigment { color rgb <0.9, 0.8, 0.2> } }
