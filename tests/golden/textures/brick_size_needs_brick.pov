#version 3.7;
// brick_size goes with brick alone.
#declare P = pigment { checker brick_size <1, 2, 3> }  // expect error: 3:32 brick_size
