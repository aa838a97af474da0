// One sphere, one plane, one light: the smallest scene with a shadow.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <5, 10, -5> color rgb 1 }
sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0.2, 0.2> } }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.8> } }
