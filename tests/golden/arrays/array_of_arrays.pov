#version 3.7;
// An element may itself be an array; its elements are reached with a second subscript.
#declare Inner1 = array[2] {1, 2}
#declare Inner2 = array[3] {3, 4, 5}
#declare Outer = array[2] {Inner1, Inner2}
#debug concat(str(dimension_size(Outer[0], 1), 0, 0), " ", str(dimension_size(Outer[1], 1), 0, 0), "\n")   // expect: 2 3
#declare Second = Outer[1];
#debug concat(str(Second[2], 0, 0), "\n")                                     // expect: 5
#debug concat(str(Outer[1][2], 0, 0), "\n")                                   // expect: 5
