#version 3.7;
// min and max take two or more arguments; select(A, B, C[, D]) picks by the sign of A.
#debug concat(str(min(3, 1), 0, 0), " ", str(max(3, 1), 0, 0), "\n")                     // expect: 1 3
#debug concat(str(min(5, 3, 8, 1, 9), 0, 0), " ", str(max(5, 3, 8, 1, 9), 0, 0), "\n")   // expect: 1 9
#debug concat(str(min(-2.5, -7, 0), 0, 1), " ", str(max(-2.5, -7, -0.5), 0, 1), "\n")    // expect: -7.0 -0.5
#for (A, -2, 2)
  #debug concat("A=", str(A, 0, 0), ": select3 ", str(select(A, -1, 1), 0, 0), " select4 ", str(select(A, -1, 0, 1), 0, 0), "\n")
#end
// expect: A=-2: select3 -1 select4 -1
// expect: A=-1: select3 -1 select4 -1
// expect: A=0: select3 1 select4 0
// expect: A=1: select3 1 select4 1
// expect: A=2: select3 1 select4 1
