#version 3.7;
// There is no ^ (power) operator in POV-Ray's language: use pow().
#debug concat(str(pow(2, 3), 0, 0), "\n")       // expect: 8
#declare A = 2^3;                               // expect error: 4:15
