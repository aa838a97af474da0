#version 3.7;
// The dot operator takes one component of a vector or a colour.
#declare V = <1.5, 2.5, 3.5>;
#debug concat(str(V.x, 0, 1), " ", str(V.y, 0, 1), " ", str(V.z, 0, 1), "\n")    // expect: 1.5 2.5 3.5
#declare UV = <7, 8>;
#debug concat(str(UV.u, 0, 0), " ", str(UV.v, 0, 0), " ", str(UV.x, 0, 0), " ", str(UV.y, 0, 0), "\n")   // expect: 7 8 7 8
#declare V4 = <1, 2, 3, 4>;
#debug concat(str(V4.x, 0, 0), " ", str(V4.t, 0, 0), "\n")          // expect: 1 4
#declare C = rgbft <0.1, 0.2, 0.3, 0.4, 0.5>;
#debug concat(str(C.red, 0, 1), " ", str(C.green, 0, 1), " ", str(C.blue, 0, 1), " ",
              str(C.filter, 0, 1), " ", str(C.transmit, 0, 1), "\n")              // expect: 0.1 0.2 0.3 0.4 0.5
#debug concat(str(C.x, 0, 1), " ", str(C.y, 0, 1), " ", str(C.z, 0, 1), " ", str(C.t, 0, 1), "\n")   // expect: 0.1 0.2 0.3 0.4
#declare G = rgb <0.2, 0.4, 0.6>;
#debug concat("gray ", str(G.gray, 0, 4), "\n")                      // expect: gray 0.3634
#debug concat(str(<4, 5, 6>.y, 0, 0), " ", str((x + 2 * y).y, 0, 0), "\n")   // expect: 5 2
