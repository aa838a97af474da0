#version 3.7;
// substr past the end of the string is an error.
#debug concat(substr("ABC", 2, 2), "\n")        // expect: BC
#debug concat(substr("ABC", 2, 3), "\n")        // expect error: 4:15 substr
