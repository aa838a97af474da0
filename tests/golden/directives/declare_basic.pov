#version 3.7;
// #declare creates an identifier; a later #declare replaces its value, even with one of another type.
// Identifiers are case-sensitive.
#declare A = 1;
#debug concat("A=", str(A, 0, 0), "\n")                      // expect: A=1
#declare A = A + 41;
#debug concat("A=", str(A, 0, 0), "\n")                      // expect: A=42
#declare A = "now a string";
#debug concat("A=", A, "\n")                                 // expect: A=now a string
#declare V = <1, 2, 3>;
#declare V = V * 2;
#debug concat("V=", vstr(3, V, ",", 0, 0), "\n")             // expect: V=2,4,6
#declare a = 5;
#declare B = 6;
#declare b = 7;
#debug concat("a=", str(a, 0, 0), " B=", str(B, 0, 0), " b=", str(b, 0, 0), "\n")  // expect: a=5 B=6 b=7
#declare Long_Name_With_Digits_123 = 8;
#debug concat(str(Long_Name_With_Digits_123, 0, 0), "\n")   // expect: 8
