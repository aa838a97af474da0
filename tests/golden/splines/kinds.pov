#version 3.7;
// The four spline kinds, inside and beyond their keys, and the kind given at the call.
#macro P(V) #debug concat("(", vstr(3, V, ",", 0, 4), ")") #end
#declare A = spline { linear_spline 0, <0,0,0> 1, <1,2,3> 3, <5,0,-1> 4, <2,2,2> }
P(A(-1)) #debug "\n"  // expect: (0.0000,0.0000,0.0000)
P(A(0.5)) #debug "\n"  // expect: (0.5000,1.0000,1.5000)
P(A(2)) #debug "\n"  // expect: (3.0000,1.0000,1.0000)
P(A(5)) #debug "\n"  // expect: (2.0000,2.0000,2.0000)
P(A(2, quadratic_spline)) #debug "\n"  // expect: (2.6667,2.0000,2.6667)
P(A(2, cubic_spline)) #debug "\n"  // expect: (3.5000,1.0000,1.0000)
P(A(2, natural_spline)) #debug "\n"  // expect: (3.7500,1.0000,1.0000)
P(A(0.5, cubic_spline)) #debug "\n"  // expect: (1.0000,2.0000,3.0000)
P(A(3.5, cubic_spline)) #debug "\n"  // expect: (5.0000,0.0000,-1.0000)
P(A(-1, cubic_spline)) #debug "\n"  // expect: (1.0000,2.0000,3.0000)
P(A(9, cubic_spline)) #debug "\n"  // expect: (5.0000,0.0000,-1.0000)
P(A(0.5, quadratic_spline)) #debug "\n"  // expect: (0.4167,1.2500,1.9167)
P(A(3.5, quadratic_spline)) #debug "\n"  // expect: (3.9167,0.7500,0.0833)
P(A(-1, natural_spline)) #debug "\n"  // expect: (0.0000,0.0000,0.0000)
P(A(0.5, natural_spline)) #debug "\n"  // expect: (0.3125,1.2812,1.9688)
#declare M = spline { natural_spline 0, <1,0>, 1, <3,1>, 2, <7,-1>, 4, <0,2> }
P(M(0.5)) #debug "\n"  // expect: (1.6821,0.8505,0.0000)
P(M(1.5)) #debug "\n"  // expect: (5.2038,0.0734,0.0000)
P(M(3)) #debug "\n"  // expect: (5.5870,-0.6087,0.0000)
P(M(-1)) #debug "\n"  // expect: (1.0000,0.0000,0.0000)
P(M(5)) #debug "\n"  // expect: (0.0000,2.0000,0.0000)
#declare N = spline { quadratic_spline 0, <1,0>, 1, <3,1>, 2, <7,-1>, 4, <0,2> }
P(N(0.5)) #debug "\n"  // expect: (1.7500,0.8750,0.0000)
P(N(1.5)) #debug "\n"  // expect: (4.7500,0.3750,0.0000)
P(N(3)) #debug "\n"  // expect: (6.0000,-0.6667,0.0000)
P(N(-1)) #debug "\n"  // expect: (1.0000,0.0000,0.0000)
P(N(5)) #debug "\n"  // expect: (0.0000,2.0000,0.0000)
#declare O = spline { cubic_spline 0, <1,0>, 1, <3,1>, 2, <7,-1>, 4, <0,2>, 5, <1,1> }
P(O(0.5)) #debug "\n"  // expect: (3.0000,1.0000,0.0000)
P(O(1.5)) #debug "\n"  // expect: (5.3438,-0.0312,0.0000)
P(O(3)) #debug "\n"  // expect: (3.8750,0.3750,0.0000)
P(O(4.5)) #debug "\n"  // expect: (0.0000,2.0000,0.0000)
P(O(-1)) #debug "\n"  // expect: (3.0000,1.0000,0.0000)
