#version 3.7;
// min_extent and max_extent give POV-Ray's own bounding box of a declared object.
#macro E(Name, O)
  #debug concat(Name, " ", vstr(3, min_extent(O), ",", 0, 4), " ", vstr(3, max_extent(O), ",", 0, 4), "\n")
#end
#declare S = sphere { <1, 2, 3>, 2 }
E("sphere", S)   // expect: sphere -1.0000,0.0000,1.0000 3.0000,4.0000,5.0000
E("moved", sphere { 0, 1 scale 2 rotate 30*y translate x })   // expect: moved -1.0000,-2.0000,-2.0000 3.0000,2.0000,2.0000
#declare A = sphere { <1, 2, 3>, 2 scale <1, 2, 3> rotate 30*y }
E("stretched", A)   // expect: stretched 0.6340,0.0000,1.0981 10.0981,8.0000,13.4904
#declare B = box { <1, 2, 3>, <-1, -2, -3> rotate 45*z }
E("box", B)   // expect: box -2.1213,-2.1213,-3.0000 2.1213,2.1213,3.0000
#declare C = cylinder { 0, x, 0.5 }
E("cylinder", C)   // expect: cylinder 0.0000,-0.5000,-0.5000 1.0000,0.5000,0.5000
#declare K = cone { 0, 0.5, <1, 2, 3>, 1 }
E("cone", K)   // expect: cone -1.0396,-0.9207,-0.8018 2.0396,2.9207,3.8018
#declare D = disc { <1, 2, 3>, y, 2 }
E("disc", D)   // expect: disc -1.0000,1.9990,1.0000 3.0000,2.0010,5.0000
#declare T = torus { 2, 0.5 rotate 45*x }
E("torus", T)   // expect: torus -2.5000,-2.1213,-2.1213 2.5000,2.1213,2.1213
#declare Tr = mesh { triangle { <0, 0, 0>, <1, 2, 3>, <-1, 0, 2> } triangle { <5, 0, 0>, <1, 2, 3>, <-1, 0, 2> } }
E("mesh", Tr)   // expect: mesh -1.0000,0.0000,0.0000 5.0000,2.0000,3.0000
#declare Q = quadric { <1, 4, 1>, <0, 0, 0>, <0, 0, 0>, -1 }
E("quadric", Q)   // expect: quadric -1.0000,-0.5000,-1.0000 1.0000,0.5000,1.0000
#declare U = union { sphere { 0, 1 } box { <2, 2, 2>, <3, 3, 3> } }
E("union", U)   // expect: union -1.0000,-1.0000,-1.0000 3.0000,3.0000,3.0000
#declare I = intersection { sphere { 0, 1 } box { <0.5, 0.5, 0.5>, <3, 3, 3> } }
E("intersection", I)   // expect: intersection 0.5000,0.5000,0.5000 1.0000,1.0000,1.0000
#declare Dif = difference { sphere { 0, 1 } box { <0.5, 0.5, 0.5>, <3, 3, 3> } }
E("difference", Dif)   // expect: difference -1.0000,-1.0000,-1.0000 1.0000,1.0000,1.0000
#declare IP = intersection { plane { y, 0.5 } sphere { 0, 1 } }
E("cut by a plane", IP)   // expect: cut by a plane -1.0000,-1.0000,-1.0000 1.0000,0.5000,1.0000
#declare L = lathe { linear_spline 3, <0, 0>, <1, 1>, <0, 2> }
E("lathe", L)   // expect: lathe -1.0000,0.0000,-1.0000 1.0000,2.0000,1.0000
#declare P = prism { 0, 1, 4, <0, 0>, <1, 0>, <1, 1>, <0, 0> }
E("prism", P)   // expect: prism 0.0000,0.0000,0.0000 1.0000,1.0000,1.0000
#declare Sw = sphere_sweep { linear_spline 2, <0, 0, 0>, 1, <1, 0, 0>, 0.5 }
E("sphere_sweep", Sw)   // expect: sphere_sweep -1.0000,-1.0000,-1.0000 1.5000,1.0000,1.0000
