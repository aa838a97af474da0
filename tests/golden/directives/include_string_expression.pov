#version 3.7;
// The file name of #include may be any string expression.
#declare Counter = 10;
#declare Shadow = "main's";
#declare Base = "local_inside";
#include concat(Base, ".inc")           // expect: inside: Shadow=include's IncLocal=100
#debug concat("Counter=", str(Counter, 0, 0), "\n")        // expect: Counter=11
