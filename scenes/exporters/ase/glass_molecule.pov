#include "colors.inc"
#include "finish.inc"

global_settings {assumed_gamma 1 max_trace_level 6}
background {color White}
camera {orthographic
  right -2.46*x up 2.34*y
  direction 1.00*z
  location <0,0,50.00> look_at <0,0,0>}
light_source {<  2.00,   3.00,  40.00> color White}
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
#declare Rcell = 0.050;
#declare Rbond = 0.100;

#macro atom(LOC, R, COL, TRANS, FIN)
  sphere{LOC, R texture{pigment{color COL transmit TRANS} finish{FIN}}}
#end
#macro constrain(LOC, R, COL, TRANS FIN)
union{torus{R, Rcell rotate 45*z texture{pigment{color COL transmit TRANS} finish{FIN}}}
     torus{R, Rcell rotate -45*z texture{pigment{color COL transmit TRANS} finish{FIN}}}
     translate LOC}
#end

// no cell vertices
atom(< -0.14,   0.00,  -0.69>, 0.76, rgb <0.56, 0.56, 0.56>, 0.6, glass) // #0
atom(<  0.86,   0.38,  -0.48>, 0.31, rgb <1.00, 1.00, 1.00>, 0.3, glass2) // #1
atom(< -0.38,  -0.81,   0.00>, 0.31, rgb <1.00, 1.00, 1.00>, 0.3, glass) // #2
atom(< -0.17,  -0.38,  -1.71>, 0.31, rgb <1.00, 1.00, 1.00>, 0.3, glass2) // #3
atom(< -0.86,   0.81,  -0.58>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, ase2) // #4
cylinder {< -0.14,   0.00,  -0.69>, <  0.36,   0.19,  -0.59>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.6} finish{glass}}}
cylinder {<  0.86,   0.38,  -0.48>, <  0.36,   0.19,  -0.59>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.3} finish{glass2}}}
cylinder {< -0.14,   0.00,  -0.69>, < -0.26,  -0.40,  -0.35>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.6} finish{glass}}}
cylinder {< -0.38,  -0.81,   0.00>, < -0.26,  -0.40,  -0.35>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.3} finish{glass}}}
cylinder {< -0.14,   0.00,  -0.69>, < -0.16,  -0.19,  -1.20>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.6} finish{glass}}}
cylinder {< -0.17,  -0.38,  -1.71>, < -0.16,  -0.19,  -1.20>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.3} finish{glass2}}}
cylinder {< -0.14,   0.00,  -0.69>, < -0.50,   0.40,  -0.63>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.6} finish{glass}}}
cylinder {< -0.86,   0.81,  -0.58>, < -0.50,   0.40,  -0.63>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{ase2}}}
// no constraints
