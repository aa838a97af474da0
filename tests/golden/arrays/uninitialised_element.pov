#version 3.7;
// Reading an array element that was never assigned is an error.
#declare A = array[4];
#declare A[0] = 1;
#debug concat(str(A[0], 0, 0), "\n")              // expect: 1
#declare B = A[3] + 1;                             // expect error: 6:14
