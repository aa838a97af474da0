#version 3.7;
// vlength gives the length of a vector, vnormalize a unit vector in its direction.
#debug concat(str(vlength(<3, 4, 0>), 0, 6), " ", str(vlength(<1, 1, 1>), 0, 10), " ", str(vlength(-2 * y), 0, 6), "\n")   // expect: 5.000000 1.7320508076 2.000000
#declare N = vnormalize(<3, 4, 12>);
#debug concat(vstr(3, N, ", ", 0, 10), "\n")                             // expect: 0.2307692308, 0.3076923077, 0.9230769231
#debug concat(str(vlength(N), 0, 10), "\n")                              // expect: 1.0000000000
#debug concat(vstr(3, vnormalize(<-2, 2, 1>), ", ", 0, 6), "\n")         // expect: -0.666667, 0.666667, 0.333333
#debug concat("distance ", str(vlength(<4, 6, 8> - <1, 2, 8>), 0, 3), "\n")  // expect: distance 5.000
