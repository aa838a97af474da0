// The perspective camera as PyMOL writes it: at the origin, looking down -z through a direction
// vector (the view angle follows from its length), right x*aspect; no #version and no
// assumed_gamma, so POV-Ray turns gamma handling off; objects far down -z, a light far away.
// reference: --tolerance 0.0045 --max-fraction 0.0002
camera {direction<0.0,0.0,  -2.600>
 location <0.0 , 0.0 , 0.0>
 right 1.3333333333*x up y
 }
light_source{<4000.0001,4000.0001,10000.0001> rgb<1.0,1.0,1.0>}
background { color rgb <0.08, 0.1, 0.15> }
sphere{<2.0,1.5,-30.0>, 1.5
pigment{color rgb<0.9,0.2,0.2>}
finish{ambient 0.2 diffuse 0.8}}
sphere{<-3.0,-1.0,-32.0>, 2.0
pigment{color rgb<0.2,0.9,0.2>}
finish{ambient 0.2 diffuse 0.8}}
cylinder{<2.0,1.5,-30.0>,
<-3.0,-1.0,-32.0>,
 0.4 open
pigment{color rgb<0.9,0.9,0.2>}
finish{ambient 0.2 diffuse 0.8}}
sphere{<0.5,-3.0,-28.0>, 1.0
pigment{color rgb<0.3,0.4,1.0>}
finish{ambient 0.2 diffuse 0.8}}
