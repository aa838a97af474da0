#version 3.7;
// spline { S ... } copies S, may change its kind and add keys; S itself is unchanged.
#macro P(V) #debug concat("(", vstr(3, V, ",", 0, 4), ")") #end
#declare A = spline { linear_spline 0, <0,0,0> 1, <1,2,3> 3, <5,0,-1> 4, <2,2,2> }
#declare B = spline { A cubic_spline 2, <1,1,1> }
P(B(2)) #debug "\n"  // expect: (1.0000,1.0000,1.0000)
P(B(1.5)) #debug "\n"  // expect: (0.8125,1.6875,2.3125)
P(A(2)) #debug "\n"  // expect: (3.0000,1.0000,1.0000)
#declare C = spline { A natural_spline }
P(C(1.5)) #debug "\n"  // expect: (2.2812,1.7812,2.4688)
P(A(1.5)) #debug "\n"  // expect: (2.0000,1.5000,2.0000)
// A spline as a function of one parameter.
#declare F = function { spline { A } }
#declare G = function { F(x).x + F(y).z * 10 }
#debug concat(str(G(0.5, 2, 0), 0, 4), "\n")  // expect: 10.5000
P(F(0.5)) #debug "\n"  // expect: (0.5000,1.0000,1.5000)
