#include "colors.inc"
#include "finish.inc"

global_settings {assumed_gamma 1 max_trace_level 6}
background {color White}
camera {orthographic
  right -4.54*x up 6.34*y
  direction 1.00*z
  location <0,0,50.00> look_at <0,0,0>}
light_source {<  2.00,   3.00,  40.00> color White}
// no area light
fog {fog_type 1 distance 50.0000 color color White}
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
atom(< -1.50,  -0.85,  -2.60>, 0.66, rgb <1.00, 0.05, 0.05>, 0.0, jmol) // #0
atom(< -1.50,   0.11,  -2.73>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, jmol) // #1
atom(< -1.50,  -1.21,  -3.50>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, jmol) // #2
atom(<  1.50,  -0.85,  -2.60>, 0.66, rgb <1.00, 0.05, 0.05>, 0.0, jmol) // #3
atom(<  1.50,   0.11,  -2.73>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, jmol) // #4
atom(<  1.50,  -1.21,  -3.50>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, jmol) // #5
atom(< -1.50,   1.75,  -1.10>, 0.66, rgb <1.00, 0.05, 0.05>, 0.0, jmol) // #6
atom(< -1.50,   2.71,  -1.23>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, jmol) // #7
atom(< -1.50,   1.39,  -2.00>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, jmol) // #8
atom(<  1.50,   1.75,  -1.10>, 0.66, rgb <1.00, 0.05, 0.05>, 0.0, jmol) // #9
atom(<  1.50,   2.71,  -1.23>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, jmol) // #10
atom(<  1.50,   1.39,  -2.00>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, jmol) // #11
atom(< -1.50,  -2.35,   0.00>, 0.66, rgb <1.00, 0.05, 0.05>, 0.0, jmol) // #12
atom(< -1.50,  -1.39,  -0.13>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, jmol) // #13
atom(< -1.50,  -2.71,  -0.90>, 0.31, rgb <1.00, 1.00, 1.00>, 0.0, jmol) // #14

// no constraints
