#version 3.7;
// trace(OBJECT, START, DIRECTION [, NORMAL]) gives the first hit, and its normal in NORMAL; a miss
// gives <0,0,0> and sets NORMAL to <0,0,0>.
#macro T(Name, O, P, D)
  #local N = <9, 9, 9>;
  #local H = trace(O, P, D, N);
  #debug concat(Name, " ", vstr(3, H, ",", 0, 4), " n ", vstr(3, N, ",", 0, 4), "\n")
#end
#declare S = sphere { 0, 1 }
T("sphere", S, <0, 0, -5>, z)   // expect: sphere 0.0000,0.0000,-1.0000 n 0.0000,0.0000,-1.0000
T("longer direction", S, <0, 0, -5>, 2*z)   // expect: longer direction 0.0000,0.0000,-1.0000 n 0.0000,0.0000,-1.0000
T("from inside", S, <0, 0, 0>, z)   // expect: from inside 0.0000,0.0000,1.0000 n 0.0000,0.0000,1.0000
T("miss", S, <0, 3, -5>, z)   // expect: miss 0.0000,0.0000,0.0000 n 0.0000,0.0000,0.0000
T("behind", S, <0, 0, 5>, z)   // expect: behind 0.0000,0.0000,0.0000 n 0.0000,0.0000,0.0000
#declare B = box { -1, 1 rotate 30*y }
T("box", B, <0.2, 0.1, -5>, z)   // expect: box 0.2000,0.1000,-1.2702 n -0.5000,0.0000,-0.8660
#declare P = plane { y, 0 }
T("plane", P, <0, 5, 0>, <1, -1, 0>)   // expect: plane 5.0000,0.0000,0.0000 n 0.0000,1.0000,0.0000
#declare U = union { sphere { 0, 1 } sphere { <0, 0, 3>, 1 } }
T("union", U, <0, 0, -5>, z)   // expect: union 0.0000,0.0000,-1.0000 n 0.0000,0.0000,-1.0000
#declare Tor = torus { 2, 0.5 }
T("torus", Tor, <-5, 0, 0>, x)   // expect: torus -2.5000,0.0000,0.0000 n -1.0000,0.0000,0.0000
T("torus hole", Tor, <0, 5, 0>, -y)   // expect: torus hole 0.0000,0.0000,0.0000 n 0.0000,0.0000,0.0000
#declare D = disc { 0, y, 1 }
T("disc", D, <0.5, 5, 0>, -y)   // expect: disc 0.5000,0.0000,0.0000 n 0.0000,1.0000,0.0000
#declare Tri = triangle { <-1, 0, -1>, <1, 0, -1>, <0, 0, 1> }
T("triangle", Tri, <0, 5, 0>, -y)   // expect: triangle 0.0000,0.0000,0.0000 n 0.0000,1.0000,0.0000
#declare K = cone { 0, 1, y, 0 }
T("cone", K, <0, 0.5, -5>, z)   // expect: cone 0.0000,0.5000,-0.5000 n 0.0000,0.7071,-0.7071
#declare Cl = sphere { 0, 1 clipped_by { plane { z, -0.5 } } }
T("clipped", Cl, <0, 0, 5>, -z)   // expect: clipped 0.0000,0.0000,-1.0000 n 0.0000,0.0000,-1.0000
#declare I = intersection { sphere { 0, 1 } sphere { x, 1 } }
T("intersection", I, <-5, 0, 0>, x)   // expect: intersection 0.0000,0.0000,0.0000 n -1.0000,0.0000,0.0000
#declare Sc = sphere { 0, 1 scale <2, 1, 1> }
T("scaled", Sc, <-5, 0, 0>, x)   // expect: scaled -2.0000,0.0000,0.0000 n -1.0000,0.0000,0.0000
#declare Mesh = mesh { triangle { <-1, 0, -1>, <1, 0, -1>, <0, 0, 1> } translate y }
T("mesh", Mesh, <0, 5, 0>, -y)   // expect: mesh 0.0000,1.0000,0.0000 n 0.0000,1.0000,0.0000
