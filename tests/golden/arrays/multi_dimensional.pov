#version 3.7;
// Multi-dimensional arrays and their initialisers; dimensions and dimension_size.
#declare Digits = array[3][4] {
  {1, 2, 3, 4},
  {5, 6, 7, 8},
  {9, 10, 11, 12}
}
#debug concat("dimensions ", str(dimensions(Digits), 0, 0), ": ", str(dimension_size(Digits, 1), 0, 0), " x ", str(dimension_size(Digits, 2), 0, 0), "\n")   // expect: dimensions 2: 3 x 4
#for (R, 0, 2)
  #declare Line = "";
  #for (C, 0, 3)
    #declare Line = concat(Line, str(Digits[R][C], 3, 0));
  #end
  #debug concat(Line, "\n")
#end
// expect:   1  2  3  4
// expect:   5  6  7  8
// expect:   9 10 11 12
#declare Cube = array[2][2][2];
#for (I, 0, 1) #for (J, 0, 1) #for (K, 0, 1)
  #declare Cube[I][J][K] = I * 100 + J * 10 + K;
#end #end #end
#debug concat(str(Cube[1][0][1], 0, 0), " ", str(Cube[0][1][1], 0, 0), " dims ", str(dimensions(Cube), 0, 0), "\n")   // expect: 101 11 dims 3
#declare Five = array[1][2][1][2][1];
#debug concat("five dimensions: ", str(dimensions(Five), 0, 0), ", size of the 4th: ", str(dimension_size(Five, 4), 0, 0), "\n")   // expect: five dimensions: 5, size of the 4th: 2
