#version 3.7;
// Shapes POV-Ray cannot bound have a box of +-1e10, and so has a union holding one.
#declare P = plane { y, 1 }
#debug concat(vstr(3, min_extent(P) / 1e10, ",", 0, 1), " ", vstr(3, max_extent(P) / 1e10, ",", 0, 1), "\n")   // expect: -1.0,-1.0,-1.0 1.0,1.0,1.0
#declare U = union { plane { y, 0 } sphere { 0, 1 } }
#debug concat(vstr(3, max_extent(U) / 1e10, ",", 0, 1), "\n")   // expect: 1.0,1.0,1.0
#declare Poly = poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> }
#debug concat(vstr(3, max_extent(Poly) / 1e10, ",", 0, 1), "\n")   // expect: 1.0,1.0,1.0
