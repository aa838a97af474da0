// Object flags: no_shadow (the left sphere casts no shadow), no_image (the middle sphere is not seen
// but shadows the floor and shows in the mirror), no_reflection (the right sphere is seen but not
// in the mirror), and double_illuminate (of two discs lit from behind, the right one is lit on the
// side that faces the camera too).
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 1, 0> angle 55 }
light_source { <-1, 9, 6> color rgb 1 }
background { color rgb <0.4, 0.5, 0.6> }
plane { y, 0 pigment { color rgb 0.8 } }
box { <-5, 0, 3>, <5, 2, 3.1> pigment { color rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.85 } }
sphere { <-2.2, 0.7, 0>, 0.7 pigment { color rgb <0.9, 0.3, 0.2> } no_shadow }
sphere { < 0,   0.7, 0>, 0.7 pigment { color rgb <0.3, 0.8, 0.3> } no_image }
sphere { < 2.2, 0.7, 0>, 0.7 pigment { color rgb <0.3, 0.4, 0.9> } no_reflection }
disc { <-1.2, 2.8, 1.5>, -z, 0.5 pigment { color rgb <1, 0.9, 0.5> } }
disc { < 1.2, 2.8, 1.5>, -z, 0.5 pigment { color rgb <1, 0.9, 0.5> } double_illuminate }
