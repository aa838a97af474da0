// The orthographic camera as PyMOL writes it: on +z, look_at <0, 0, -1>, a mirrored right vector
// (right -x) whose lengths give the visible width and height; no #version and no assumed_gamma
// (gamma handling off), as PyMOL's files have.
// reference: --tolerance 0.0045 --max-fraction 0.0002
camera {orthographic location <0.0 , 0.0 , 40.0000000000>
look_at  <0.0 , 0.0 , -1.0> right -12.0000000000*x up 9.0000000000*y}
light_source{<4000.0001,4000.0001,10000.0001> rgb<1.0,1.0,1.0>}
light_source{<-3000.0,0.0,5000.0> rgb<0.3,0.3,0.4>}
background { color rgb <1.0, 1.0, 1.0> }
sphere{<3.0,2.0,-1.0>, 1.6
pigment{color rgb<0.9,0.2,0.2>}
finish{ambient 0.15 diffuse 0.85}}
sphere{<-3.0,-1.0,0.0>, 2.0
pigment{color rgb<0.2,0.8,0.3>}
finish{ambient 0.15 diffuse 0.85}}
sphere{<2.5,-2.5,1.0>, 1.0
pigment{color rgb<0.3,0.4,1.0>}
finish{ambient 0.15 diffuse 0.85}}
cylinder{<3.0,2.0,-1.0>,
<-3.0,-1.0,0.0>,
 0.3
pigment{color rgb<0.9,0.9,0.2>}
finish{ambient 0.15 diffuse 0.85}}
