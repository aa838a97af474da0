#version 3.7;
// Array initialisers hold any rvalue: floats, strings, vectors, expressions.
#declare Names = array[3] {"red", "green", concat("bl", "ue")}
#declare Points = array[2] {<1, 2, 3>, x + y * 2}
#declare Sums = array[4] {1 + 1, 2 * 3, -4, pow(2, 3)}
#debug concat(Names[0], " ", Names[1], " ", Names[2], "\n")                 // expect: red green blue
#debug concat(vstr(3, Points[0], ",", 0, 0), " ", vstr(3, Points[1], ",", 0, 0), "\n")   // expect: 1,2,3 1,2,0
#debug concat(str(Sums[0], 0, 0), " ", str(Sums[1], 0, 0), " ", str(Sums[2], 0, 0), " ", str(Sums[3], 0, 0), "\n")   // expect: 2 6 -4 8
#declare Grid = array[2][2] {{"a", "b"}, {"c", "d"}}
#debug concat(Grid[1][0], Grid[0][1], "\n")                                 // expect: cb
#declare Names[1] = "lime";
#debug concat(Names[1], "\n")                                                // expect: lime
