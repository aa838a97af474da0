#version 3.7;
// A triangle has no inside: inside() refuses it.
#declare T = triangle { <-1, 0, -1>, <1, 0, -1>, <0, 0, 1> }
#declare A = inside(T, <0, 0, 0>);
// expect error: 4:21 Solid object
