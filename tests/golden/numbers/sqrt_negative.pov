#version 3.7;
// The square root of a negative number is an error.
#debug concat(str(sqrt(4), 0, 0), "\n")            // expect: 2
#declare A = sqrt(-4);                             // expect error: 4:14 sqrt
