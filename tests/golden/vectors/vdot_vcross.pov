#version 3.7;
// vdot is the dot product (a float), vcross the cross product (a vector).
#debug concat(str(vdot(<1, 2, 3>, <4, 5, 6>), 0, 3), " ", str(vdot(x, y), 0, 3), " ", str(vdot(<1.5, -2, 0.25>, <2, 3, -4>), 0, 3), "\n")   // expect: 32.000 0.000 -4.000
#debug concat(vstr(3, vcross(x, y), ",", 0, 1), " ", vstr(3, vcross(y, x), ",", 0, 1), "\n")   // expect: 0.0,0.0,1.0 0.0,0.0,-1.0
#debug concat(vstr(3, vcross(<1, 2, 3>, <4, 5, 6>), ",", 0, 1), "\n")                      // expect: -3.0,6.0,-3.0
#debug concat(vstr(3, vcross(<2, 3, 4>, <2, 3, 4> * 2), ",", 0, 1), "\n")                  // expect: 0.0,0.0,0.0
#declare A = <1.25, -0.5, 2>;
#declare B = <-3, 0.75, 1.5>;
#declare C = vcross(A, B);
#debug concat(str(vdot(C, A), 0, 6), " ", str(vdot(C, B), 0, 6), "\n")                     // expect: 0.000000 0.000000
