#version 3.7;
// Dividing by zero only warns; the result is an infinity, which str prints as inf.
#declare A = 1 / 0;
#debug concat(str(A, 0, 3), " ", str(-1 / 0, 0, 3), "\n")        // expect: inf inf
#debug concat(str((A > 1e300), 0, 0), "\n")                      // expect: 1
