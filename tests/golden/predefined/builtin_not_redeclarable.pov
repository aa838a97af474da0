#version 3.7;
// Built-in identifiers such as pi cannot be re-declared.
#debug concat(str(pi, 0, 4), "\n")            // expect: 3.1416
#declare pi = 3;                               // expect error: 4:10
