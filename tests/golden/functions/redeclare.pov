#version 3.7;
// A function cannot be redeclared, not even by a macro's #local, until it is #undef'd.
#declare F = function { x }
#undef F
#declare F = function { y }
#debug concat(str(F(1, 2, 3), 0, 3), "\n")  // expect: 2.000
#declare F = 3;
// expect error: 7:10
