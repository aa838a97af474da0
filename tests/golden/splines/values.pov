#version 3.7;
// A spline's values share one buffer: each sets only its own components (a float sets two).
#macro P(V) #debug concat("(", vstr(5, V, ",", 0, 4), ")") #end
#declare A = spline { 0, 1 1, <1,2,3> }
P(A(0.5)) #debug "\n"  // expect: (1.0000,1.5000,1.5000,0.0000,0.0000)
P(A(0)) #debug "\n"  // expect: (1.0000,1.0000,0.0000,0.0000,0.0000)
#declare B = spline { 0, <1,2,3> 1, 5 }
P(B(0.5)) #debug "\n"  // expect: (3.0000,3.5000,3.0000,0.0000,0.0000)
P(B(1)) #debug "\n"  // expect: (5.0000,5.0000,3.0000,0.0000,0.0000)
#declare C = spline { 0, <1,2,3,4,5> 1, <1,2> }
P(C(0.5)) #debug "\n"  // expect: (1.0000,2.0000,3.0000,4.0000,5.0000)
#declare D = spline { 0, <1,2> 1, <3,4> }
#declare d = D(0.5);
#debug concat(str(d.u, 0, 3), " ", str(d.v, 0, 3), "\n")  // expect: 2.000 3.000
#declare E = spline { cubic_spline -1, 0 0, 1 1, 3 2, 5 }
#debug concat(vstr(2, E(0.5), ",", 0, 4), "\n")  // expect: 1.9375,1.9375
#declare T = 2;
#declare Q = spline { T, 1 T + 1, 2 }
P(Q(2.5)) #debug "\n"  // expect: (1.5000,1.5000,0.0000,0.0000,0.0000)
