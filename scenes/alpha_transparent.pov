// Output with an alpha channel (+UA) through see-through objects: before a transparent background
// (the default one, black with transmit 1), a transmitting sphere leaves the picture partly
// transparent, a filtering one less so, and a half-transmitting background half transparent below.
// reference: +UA --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0.8, 0> }
light_source { <-5, 8, -6> color rgb 1 }
box { <-3, -0.1, -1.5>, <3, 0, 1.5> pigment { color rgb <0.8, 0.75, 0.6> } }
sphere { <-1.6, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.3, 0.2> } }
sphere { < 0.2, 1.2, 0.8>, 0.6 pigment { color rgbt <0.2, 0.5, 0.9, 0.6> } }
sphere { < 1.8, 1.2, 0.8>, 0.6 pigment { color rgbf <0.2, 0.9, 0.5, 0.6> } }
// A pane of transmit 0.5 before the lower left corner.
box { <-4, -2, -3>, <-1, 0.3, -2.95> pigment { color rgbt <0.9, 0.9, 0.9, 0.5> } }
