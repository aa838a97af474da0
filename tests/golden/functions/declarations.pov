#version 3.7;
// Function declarations: parameter lists, default parameters x, y, z, and u/v as x/y.
#declare F = function(a, b) { a*10 + b }
#debug concat(str(F(1, 2), 0, 3), "\n")  // expect: 12.000
#declare G = function { x + y*2 + z*3 }
#debug concat(str(G(1, 2, 3), 0, 3), "\n")  // expect: 14.000
// Without a parameter called x, x is 0.
#declare H = function(a) { x + a }
#debug concat(str(H(5), 0, 3), "\n")  // expect: 5.000
// u and v are the registers of x and y.
#declare K = function(u, v) { x*10 + y }
#debug concat(str(K(3, 4), 0, 3), "\n")  // expect: 34.000
// Commas between parameters are optional, in declarations and calls.
#declare L = function(a b c) { a - b*c }
#debug concat(str(L(10 2 3), 0, 3), "\n")  // expect: 4.000
// Declared floats are read once, when the function is compiled.
#declare A = 7;
#declare C = function { A*x }
#declare A = 1;
#debug concat(str(C(2, 0, 0), 0, 3), "\n")  // expect: 14.000
// A function calls other functions; it keeps the one it called when the name is redeclared.
#declare Q = function { F(x, y) + G(x, y, z) }
#undef F
#declare F = function(a, b) { 0 }
#debug concat(str(Q(1, 2, 3), 0, 3), "\n")  // expect: 26.000
// `#declare` of a function identifier copies the function.
#declare Copy = G;
#debug concat(str(Copy(1, 1, 1) * 2, 0, 3), "\n")  // expect: 12.000
// Directives run inside function bodies.
#declare Flag = 1;
#declare D = function { #if (Flag) x #else y #end + 1 }
#debug concat(str(D(5, 6, 0), 0, 3), "\n")  // expect: 6.000
