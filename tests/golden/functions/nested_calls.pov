#version 3.7;
// Calls nested in arguments, with operands waiting on the stack: float, vector and library functions.
#include "functions.inc"
#declare F = function(a, b) { a*10 + b }
#declare G = function { x + y*2 + z*3 }
#declare B = function { transform { scale 2 translate <1, 2, 3> } }
#declare H = function { 1 + 2*(x - F(y, z*G(x, y, z) - 1) / (3 + B(x, y + 1, F(x, 2)).z)) + select(x - 1, 5, sum(i, 1, 3, F(i, G(i, x, y))), prod(j, 1, 2, j + f_sphere(x, y, z, j))) }
#debug concat(str(H(1, 2, 3), 0, 6), " ", str(H(0.5, -1, 2), 0, 6), " ", str(H(2, 0.25, -1), 0, 6), "\n")  // expect: 88.933333 7.200000 9.982500
