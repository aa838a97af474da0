#include "colors.inc"
#include "finish.inc"

global_settings {assumed_gamma 1 max_trace_level 6}
background {color White transmit 1.0}
camera {perspective
  right -14.80*x up 12.87*y
  direction 50.00*z
  location <0,0,50.00> look_at <0,0,0>}
light_source {<  5.00,   8.00,  40.00> color White}
// no area light
// no fog
#declare simple = finish {phong 0.7}
#declare pale = finish {ambient 0.5 diffuse 0.85 roughness 0.001 specular 0.200 }
#declare intermediate = finish {ambient 0.3 diffuse 0.6 specular 0.1 roughness 0.04}
#declare vmd = finish {ambient 0.0 diffuse 0.65 phong 0.1 phong_size 40.0 specular 0.5 }
#declare jmol = finish {ambient 0.2 diffuse 0.6 specular 1 roughness 0.001 metallic}
#declare ase2 = finish {ambient 0.05 brilliance 3 diffuse 0.6 metallic specular 0.7 roughness 0.04 reflection 0.15}
#declare ase3 = finish {ambient 0.15 brilliance 2 diffuse 0.6 metallic specular 1.0 roughness 0.001 reflection 0.0}
#declare glass = finish {ambient 0.05 diffuse 0.3 specular 1.0 roughness 0.001}
#declare glass2 = finish {ambient 0.01 diffuse 0.3 specular 1.0 reflection 0.25 roughness 0.001}
#declare Rcell = 0.080;
#declare Rbond = 0.100;

#macro atom(LOC, R, COL, TRANS, FIN)
  sphere{LOC, R texture{pigment{color COL transmit TRANS} finish{FIN}}}
#end
#macro constrain(LOC, R, COL, TRANS FIN)
union{torus{R, Rcell rotate 45*z texture{pigment{color COL transmit TRANS} finish{FIN}}}
     torus{R, Rcell rotate -45*z texture{pigment{color COL transmit TRANS} finish{FIN}}}
     translate LOC}
#end

cylinder {< -5.84,  -6.13,  -3.54>, <  2.75,  -6.13,  -3.54>, Rcell pigment {Black}}
cylinder {< -1.54,  -3.59, -10.53>, <  7.05,  -3.59, -10.53>, Rcell pigment {Black}}
cylinder {< -1.54,   6.13,  -6.99>, <  7.05,   6.13,  -6.99>, Rcell pigment {Black}}
cylinder {< -5.84,   3.59,   0.00>, <  2.75,   3.59,   0.00>, Rcell pigment {Black}}
cylinder {< -5.84,  -6.13,  -3.54>, < -1.54,  -3.59, -10.53>, Rcell pigment {Black}}
cylinder {<  2.75,  -6.13,  -3.54>, <  7.05,  -3.59, -10.53>, Rcell pigment {Black}}
cylinder {<  2.75,   3.59,   0.00>, <  7.05,   6.13,  -6.99>, Rcell pigment {Black}}
cylinder {< -5.84,   3.59,   0.00>, < -1.54,   6.13,  -6.99>, Rcell pigment {Black}}
cylinder {< -5.84,  -6.13,  -3.54>, < -5.84,   3.59,   0.00>, Rcell pigment {Black}}
cylinder {<  2.75,  -6.13,  -3.54>, <  2.75,   3.59,   0.00>, Rcell pigment {Black}}
cylinder {<  7.05,  -3.59, -10.53>, <  7.05,   6.13,  -6.99>, Rcell pigment {Black}}
cylinder {< -1.54,  -3.59, -10.53>, < -1.54,   6.13,  -6.99>, Rcell pigment {Black}}
atom(< -5.84,  -1.81,  -3.72>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #0
atom(< -2.97,  -1.81,  -3.72>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #1
atom(< -0.11,  -1.81,  -3.72>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #2
atom(< -4.41,  -0.96,  -6.05>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #3
atom(< -1.54,  -0.96,  -6.05>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #4
atom(<  1.32,  -0.96,  -6.05>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #5
atom(< -2.97,  -0.11,  -8.38>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #6
atom(< -0.11,  -0.11,  -8.38>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #7
atom(<  2.75,  -0.11,  -8.38>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #8
atom(< -5.84,  -0.17,  -1.37>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #9
atom(< -2.97,  -0.17,  -1.37>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #10
atom(< -0.11,  -0.17,  -1.37>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #11
atom(< -4.41,   0.67,  -3.70>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #12
atom(< -1.54,   0.67,  -3.70>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #13
atom(<  1.32,   0.67,  -3.70>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #14
atom(< -2.97,   1.52,  -6.03>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #15
atom(< -0.11,   1.52,  -6.03>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #16
atom(<  2.75,   1.52,  -6.03>, 1.21, rgb <0.75, 0.65, 0.65>, 0.0, intermediate) // #17
atom(< -4.41,   1.52,  -1.63>, 0.66, rgb <1.00, 0.05, 0.05>, 0.0, intermediate) // #18

// no constraints
