#version 3.7;
// inside(OBJECT, POINT) is 1 where the point is inside the solid.
#macro I(Name, O, P) #debug concat(Name, " ", str(inside(O, P), 0, 0), "\n") #end
#declare S = sphere { 0, 1 }
I("sphere", S, <0.5, 0, 0>)   // expect: sphere 1
I("sphere surface", S, <1, 0, 0>)   // expect: sphere surface 0
#declare B = box { -1, 1 }
I("box face", B, <1, 0, 0>)   // expect: box face 1
I("box outside", B, <1.001, 0, 0>)   // expect: box outside 0
#declare P = plane { y, 0 }
I("plane", P, <0, -1, 0>)   // expect: plane 1
#declare D = disc { 0, y, 1 }
I("under a disc", D, <5, -0.1, 0>)   // expect: under a disc 1
#declare C = cylinder { 0, y, 1 open }
I("open cylinder", C, <0, 0.5, 0>)   // expect: open cylinder 1
#declare K = cone { 0, 1, y, 0 }
I("cone", K, <0.6, 0.5, 0>)   // expect: cone 0
#declare T = torus { 1, 0.5 }
I("torus", T, <1, 0, 0>)   // expect: torus 1
I("torus hole", T, <0, 0, 0>)   // expect: torus hole 0
#declare Inv = sphere { 0, 1 inverse }
I("inverse", Inv, <0, 0, 0>)   // expect: inverse 0
#declare Dif = difference { sphere { 0, 1 } sphere { x, 1 } }
I("difference", Dif, <-0.5, 0, 0>)   // expect: difference 1
I("difference cut", Dif, <0.5, 0, 0>)   // expect: difference cut 0
#declare Cl = sphere { 0, 1 clipped_by { plane { x, 0 } } }
I("clipped", Cl, <0.5, 0, 0>)   // expect: clipped 0
#declare M = sphere { 0, 1 scale 2 translate x }
I("moved", M, <2.5, 0, 0>)   // expect: moved 1
#declare Me = mesh { triangle { <-1, 0, -1>, <1, 0, -1>, <0, 0, 1> } inside_vector y }
I("mesh", Me, <0, -0.5, 0>)   // expect: mesh 1
