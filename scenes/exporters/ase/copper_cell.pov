#include "colors.inc"
#include "finish.inc"

global_settings {assumed_gamma 1 max_trace_level 6}
background {color White}
camera {orthographic
  right -11.49*x up 9.82*y
  direction 1.00*z
  location <0,0,50.00> look_at <0,0,0>}
light_source {< 10.00,  10.00,  50.00> color White}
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
#declare Rcell = 0.040;
#declare Rbond = 0.100;

#macro atom(LOC, R, COL, TRANS, FIN)
  sphere{LOC, R texture{pigment{color COL transmit TRANS} finish{FIN}}}
#end
#macro constrain(LOC, R, COL, TRANS FIN)
union{torus{R, Rcell rotate 45*z texture{pigment{color COL transmit TRANS} finish{FIN}}}
     torus{R, Rcell rotate -45*z texture{pigment{color COL transmit TRANS} finish{FIN}}}
     translate LOC}
#end

cylinder {< -4.15,  -2.42,  -7.83>, <  2.62,  -2.42, -10.29>, Rcell pigment {Black}}
cylinder {< -3.72,   4.67,  -6.65>, <  3.04,   4.67,  -9.11>, Rcell pigment {Black}}
cylinder {< -1.30,   3.42,   0.01>, <  5.47,   3.42,  -2.45>, Rcell pigment {Black}}
cylinder {< -1.72,  -3.67,  -1.16>, <  5.04,  -3.67,  -3.62>, Rcell pigment {Black}}
cylinder {< -4.15,  -2.42,  -7.83>, < -3.72,   4.67,  -6.65>, Rcell pigment {Black}}
cylinder {<  2.62,  -2.42, -10.29>, <  3.04,   4.67,  -9.11>, Rcell pigment {Black}}
cylinder {<  5.04,  -3.67,  -3.62>, <  5.47,   3.42,  -2.45>, Rcell pigment {Black}}
cylinder {< -1.72,  -3.67,  -1.16>, < -1.30,   3.42,   0.01>, Rcell pigment {Black}}
cylinder {< -4.15,  -2.42,  -7.83>, < -1.72,  -3.67,  -1.16>, Rcell pigment {Black}}
cylinder {<  2.62,  -2.42, -10.29>, <  5.04,  -3.67,  -3.62>, Rcell pigment {Black}}
cylinder {<  3.04,   4.67,  -9.11>, <  5.47,   3.42,  -2.45>, Rcell pigment {Black}}
cylinder {< -3.72,   4.67,  -6.65>, < -1.30,   3.42,   0.01>, Rcell pigment {Black}}
atom(< -4.15,  -2.42,  -7.83>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #0
atom(< -3.44,  -0.96,  -5.87>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #1
atom(< -1.85,  -2.73,  -6.78>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #2
atom(< -2.35,  -0.64,  -8.15>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #3
atom(< -2.94,  -3.04,  -4.49>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #4
atom(< -2.22,  -1.58,  -2.53>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #5
atom(< -0.64,  -3.35,  -3.44>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #6
atom(< -1.14,  -1.27,  -4.82>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #7
atom(< -3.94,   1.13,  -7.24>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #8
atom(< -3.22,   2.59,  -5.28>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #9
atom(< -1.64,   0.82,  -6.19>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #10
atom(< -2.14,   2.90,  -7.56>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #11
atom(< -2.72,   0.50,  -3.91>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #12
atom(< -2.01,   1.96,  -1.95>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #13
atom(< -0.43,   0.19,  -2.86>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #14
atom(< -0.92,   2.28,  -4.23>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #15
atom(< -0.77,  -2.42,  -9.06>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #16
atom(< -0.05,  -0.96,  -7.10>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #17
atom(<  1.53,  -2.73,  -8.01>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #18
atom(<  1.03,  -0.64,  -9.38>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #19
atom(<  0.45,  -3.04,  -5.73>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #20
atom(<  1.16,  -1.58,  -3.77>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #21
atom(<  2.74,  -3.35,  -4.68>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #22
atom(<  2.24,  -1.27,  -6.05>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #23
atom(< -0.55,   1.13,  -8.47>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #24
atom(<  0.16,   2.59,  -6.51>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #25
atom(<  1.75,   0.82,  -7.42>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #26
atom(<  1.25,   2.90,  -8.79>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #27
atom(<  0.66,   0.50,  -5.14>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #28
atom(<  1.37,   1.96,  -3.18>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #29
atom(<  2.96,   0.19,  -4.09>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #30
atom(<  2.46,   2.28,  -5.46>, 1.32, rgb <0.78, 0.50, 0.20>, 0.0, vmd) // #31

// no constraints
