#version 3.7;
// A macro call must give exactly as many arguments as the macro has parameters.
#macro Two(A, B)
  #debug concat(str(A + B, 0, 0), "\n")
#end
Two(1, 2)                                  // expect: 3
Two(1)                                     // expect error: 7:6
