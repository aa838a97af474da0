// The camera as ASE (the Atomic Simulation Environment) writes it: orthographic, "angle 0" (which
// POV-Ray ignores), a mirrored right vector (-x) with the camera on +z looking back at the origin
// through look_at, so that +x still shows on the right; #version 3.6 and assumed_gamma 2.2 as in
// ASE's older files, colours from colors.inc, and a white background with transmit 1, which
// under #version 3.6 shows white when the output has no alpha channel.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.6;
#include "colors.inc"

global_settings {assumed_gamma 2.2 max_trace_level 6}
background {color White transmit 1.0}
camera {orthographic angle 0
  right -8.00*x up 6.00*y
  direction 50.00*z
  location <0,0,50.00> look_at <0,0,0>}
light_source {<  2.00,   3.00,  40.00> color White}
#declare atom = finish {ambient 0.2 diffuse 0.7}
sphere {< 2.00,  1.00,  0.00>, 1.00 pigment {color rgb <1.00, 0.05, 0.05>} finish {atom}}
sphere {<-2.00,  1.00,  0.00>, 0.70 pigment {color rgb <0.56, 0.56, 0.56>} finish {atom}}
sphere {< 0.00, -1.50,  1.00>, 1.20 pigment {color rgb <0.19, 0.31, 0.97>} finish {atom}}
cylinder {< 2.00,  1.00,  0.00>, < 0.00, -1.50,  1.00>, 0.15 pigment {color rgb <0.8, 0.8, 0.8>} finish {atom}}
cylinder {<-2.00,  1.00,  0.00>, < 0.00, -1.50,  1.00>, 0.15 pigment {color rgb <0.8, 0.8, 0.8>} finish {atom}}
