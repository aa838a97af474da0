#version 3.7;
// All elements of an array have the type of the first element assigned.
#declare A = array[3];
#declare A[0] = 1;
#declare A[1] = 2;
#debug concat(str(A[0] + A[1], 0, 0), "\n")       // expect: 3
#declare A[2] = "three";                           // expect error: 7:17
