#version 3.7;
// A repeat warp repeats along one axis.
#declare P = pigment { gradient x warp { repeat <1, 1, 0> } }  // expect error: 3:42 1 axis
