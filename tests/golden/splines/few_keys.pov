#version 3.7;
// Splines with too few keys for their kind, one key, and repeated keys.
#macro P(V) #debug concat("(", vstr(5, V, ",", 0, 4), ")") #end
#declare K = spline { cubic_spline 0, 1, 1, 3 }
P(K(0.5)) #debug "\n"  // expect: (2.0000,2.0000,0.0000,0.0000,0.0000)
P(K(0)) #debug "\n"  // expect: (2.0000,2.0000,0.0000,0.0000,0.0000)
#declare L = spline { cubic_spline 0, 1, 1, 3, 2, 7 }
P(L(0.5)) #debug "\n"  // expect: (3.0000,3.0000,0.0000,0.0000,0.0000)
P(L(1.5)) #debug "\n"  // expect: (3.0000,3.0000,0.0000,0.0000,0.0000)
P(L(-3)) #debug "\n"  // expect: (3.0000,3.0000,0.0000,0.0000,0.0000)
P(L(9)) #debug "\n"  // expect: (3.0000,3.0000,0.0000,0.0000,0.0000)
#declare J = spline { quadratic_spline 0, 1, 1, 3 }
P(J(0.5)) #debug "\n"  // expect: (2.0000,2.0000,0.0000,0.0000,0.0000)
P(J(3)) #debug "\n"  // expect: (3.0000,3.0000,0.0000,0.0000,0.0000)
#declare E = spline { 0, <1,2> }
P(E(3)) #debug "\n"  // expect: (1.0000,2.0000,0.0000,0.0000,0.0000)
#declare H = spline { 0, 1, 0, 3 }
P(H(0)) #debug "\n"  // expect: (3.0000,3.0000,0.0000,0.0000,0.0000)
#declare F = spline { linear_spline 1, 2, 0, 1, 2, 5 }
P(F(0.5)) #debug "\n"  // expect: (1.5000,1.5000,0.0000,0.0000,0.0000)
P(F(1.5)) #debug "\n"  // expect: (3.5000,3.5000,0.0000,0.0000,0.0000)
