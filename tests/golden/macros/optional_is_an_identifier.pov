#version 3.7;
// POV-Ray 3.7.0 has no `optional` parameters: `optional` is an ordinary identifier, so
// M(optional A) declares two parameters and calling it with one argument is an error.
#declare optional = 5;
#debug concat("optional=", str(optional, 0, 0), "\n")    // expect: optional=5
#macro M(optional A)
  #debug concat(str(optional, 0, 0), " ", str(A, 0, 0), "\n")
#end
M(1, 2)                                                  // expect: 1 2
M(3)                                                     // expect error: 10:4
