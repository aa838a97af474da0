#version 3.7;
// Transform functions: the transformed point, from expressions as a vector and inside functions by member.
#declare B = function { transform { scale 2 translate <1, 2, 3> } }
#declare V = B(1, 2, 3);
#debug concat(vstr(3, V, ",", 0, 3), "\n")  // expect: 3.000,6.000,9.000
#debug concat(str(B(1, 1, 1).y, 0, 3), " ", str(vlength(B(0, 0, 0)), 0, 3), "\n")  // expect: 4.000 3.742
#declare F = function { B(x, y, z).x + B(x, y, z).z * 10 }
#debug concat(str(F(1, 0, 1), 0, 3), "\n")  // expect: 53.000
