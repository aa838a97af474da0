#version 3.7;
// A subscript past the end of the array is an error.
#declare A = array[3] {1, 2, 3}
#debug concat(str(A[2], 0, 0), "\n")              // expect: 3
#declare B = A[3];                                 // expect error: 5:16
