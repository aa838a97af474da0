#include "colors.inc"
#include "finish.inc"

global_settings {assumed_gamma 1 max_trace_level 6}
background {color White}
camera {orthographic
  right -4.73*x up 3.44*y
  direction 1.00*z
  location <0,0,50.00> look_at <0,0,0>}
light_source {<  3.00,   4.00,  30.00> color White}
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
atom(<  1.21,  -0.24,  -0.95>, 0.76, rgb <0.56, 0.56, 0.56>, 0.0, pale) // #0
atom(< -0.17,   0.24,  -1.33>, 0.76, rgb <0.56, 0.56, 0.56>, 0.0, pale) // #1
atom(< -1.05,  -0.16,  -0.28>, 0.66, rgb <1.00, 0.05, 0.05>, 0.0, pale) // #2
atom(< -1.94,   0.15,  -0.52>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, pale) // #3
atom(< -0.17,   1.33,  -1.45>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, pale) // #4
atom(< -0.47,  -0.21,  -2.29>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, pale) // #5
atom(<  1.94,   0.03,  -1.72>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, pale) // #6
atom(<  1.52,   0.21,   0.00>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, pale) // #7
atom(<  1.21,  -1.33,  -0.83>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, pale) // #8
cylinder {<  1.21,  -0.24,  -0.95>, <  0.52,  -0.00,  -1.14>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{pale}}}
cylinder {< -0.17,   0.24,  -1.33>, <  0.52,  -0.00,  -1.14>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{pale}}}
cylinder {<  1.21,  -0.24,  -0.95>, <  1.58,  -0.11,  -1.33>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{pale}}}
cylinder {<  1.94,   0.03,  -1.72>, <  1.58,  -0.11,  -1.33>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{pale}}}
cylinder {<  1.21,  -0.24,  -0.95>, <  1.37,  -0.02,  -0.47>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{pale}}}
cylinder {<  1.52,   0.21,   0.00>, <  1.37,  -0.02,  -0.47>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{pale}}}
cylinder {<  1.21,  -0.24,  -0.95>, <  1.21,  -0.79,  -0.89>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{pale}}}
cylinder {<  1.21,  -1.33,  -0.83>, <  1.21,  -0.79,  -0.89>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{pale}}}
cylinder {< -0.17,   0.24,  -1.33>, < -0.61,   0.04,  -0.81>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{pale}}}
cylinder {< -1.05,  -0.16,  -0.28>, < -0.61,   0.04,  -0.81>, Rbond texture{pigment {color rgb <1.00, 0.05, 0.05> transmit 0.0} finish{pale}}}
cylinder {< -0.17,   0.24,  -1.33>, < -0.17,   0.78,  -1.39>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{pale}}}
cylinder {< -0.17,   1.33,  -1.45>, < -0.17,   0.78,  -1.39>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{pale}}}
cylinder {< -0.17,   0.24,  -1.33>, < -0.32,   0.01,  -1.81>, Rbond texture{pigment {color rgb <0.56, 0.56, 0.56> transmit 0.0} finish{pale}}}
cylinder {< -0.47,  -0.21,  -2.29>, < -0.32,   0.01,  -1.81>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{pale}}}
cylinder {< -1.05,  -0.16,  -0.28>, < -1.50,  -0.00,  -0.40>, Rbond texture{pigment {color rgb <1.00, 0.05, 0.05> transmit 0.0} finish{pale}}}
cylinder {< -1.94,   0.15,  -0.52>, < -1.50,  -0.00,  -0.40>, Rbond texture{pigment {color rgb <1.00, 1.00, 1.00> transmit 0.0} finish{pale}}}
// no constraints
