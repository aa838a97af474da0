#version 3.7;
// Nested #for and #while loops.
#for (Row, 1, 3)
  #declare Line = "";
  #for (Col, 1, 4)
    #declare Line = concat(Line, str(Row * Col, 3, 0));
  #end
  #debug concat(Line, "\n")
#end
// expect:   1  2  3  4
// expect:   2  4  6  8
// expect:   3  6  9 12
#declare N = 0;
#declare Count = 0;
#while (N < 3)
  #for (K, 0, N)
    #declare Count = Count + 1;
  #end
  #declare N = N + 1;
#end
#debug concat("Count=", str(Count, 0, 0), "\n")      // expect: Count=6
