#version 3.7;
// Vectors have 2 to 5 components. In arithmetic a shorter vector is widened with zeros and a float
// with copies of itself; vstr prints the number of components asked for, and a lone float given to
// vstr fills only the first one (POV-Ray 3.7 does so, although its manual says otherwise).
#debug concat(vstr(2, <1, 2>, ",", 0, 0), "\n")                   // expect: 1,2
#debug concat(vstr(4, <1, 2, 3, 4>, ",", 0, 0), "\n")             // expect: 1,2,3,4
#debug concat(vstr(5, <1, 2, 3, 4, 5>, ",", 0, 0), "\n")          // expect: 1,2,3,4,5
#debug concat(vstr(5, <1, 2>, ",", 0, 0), "\n")                   // expect: 1,2,0,0,0
#debug concat(vstr(4, 9, ",", 0, 0), "\n")                        // expect: 9,0,0,0
#declare A = <1, 2> + <10, 20, 30>;
#debug concat(vstr(3, A, ",", 0, 0), "\n")                        // expect: 11,22,30
#declare B = <1, 2, 3, 4> * 2;
#debug concat(vstr(4, B, ",", 0, 0), " t=", str(B.t, 0, 0), "\n") // expect: 2,4,6,8 t=8
#declare C = <1, 2, 3, 4, 5> - 1;
#debug concat(vstr(5, C, ",", 0, 0), "\n")                        // expect: 0,1,2,3,4
#declare D = 3 * t + x;
#debug concat(vstr(4, D, ",", 0, 0), "\n")                        // expect: 1,0,0,3
#declare E = u * 2 + v;
#debug concat(vstr(2, E, ",", 0, 0), "\n")                        // expect: 2,1
