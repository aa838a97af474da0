#version 3.7;
// #debug takes a string; a float must go through str().
#debug concat(str(2.5, 0, 1), "\n")        // expect: 2.5
#debug 2.5                                 // expect error: 4:8
