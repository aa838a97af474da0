#version 3.7;
// Operators in functions: '&' binds tighter than '|', comparisons are exact and give 1 or 0.
#declare L = function { (x < 1) + (x = 2)*10 + (x & y)*100 + (x | y)*1000 }
#debug concat(str(L(2, 0, 0), 0, 3), " ", str(L(0.5, 1, 0), 0, 3), "\n")  // expect: 1010.000 1101.000
#declare P = function { x | y & z }
#debug concat(str(P(1, 0, 0), 0, 3), " ", str(P(0, 1, 0), 0, 3), "\n")  // expect: 1.000 0.000
#declare E = function { x = 0.3 }
#debug concat(str(E(0.1 + 0.2, 0, 0), 0, 3), "\n")  // expect: 0.000
#declare S = function { -x*2 - -y + +z }
#debug concat(str(S(1, 2, 3), 0, 3), "\n")  // expect: 3.000
#declare R = function { 1 + 2*3 - 8/4/2 + (1 + 2)*3 }
#debug concat(str(R(0, 0, 0), 0, 3), "\n")  // expect: 15.000
#declare T = function { x/3 + x/0.5 }
#debug concat(str(T(3, 0, 0), 0, 6), "\n")  // expect: 7.000000
