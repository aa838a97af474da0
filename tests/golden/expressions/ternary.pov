#version 3.7;
// (C ? A : B) chooses by C; A and B may be floats or vectors (POV-Ray 3.7 rejects strings there);
// it binds looser than & | and the relational operators, and nests to the right.
#debug concat(str((1 ? 10 : 20), 0, 0), "\n")                       // expect: 10
#debug concat(str((0 ? 10 : 20), 0, 0), "\n")                       // expect: 20
#debug concat(str((2 > 1 & 1 ? 10 : 20), 0, 0), "\n")               // expect: 10
#debug concat(str((0 ? 1 : 1 ? 2 : 3), 0, 0), "\n")                 // expect: 2
#debug concat(str((1 ? 1 : 0 ? 2 : 3), 0, 0), "\n")                 // expect: 1
#debug concat(str((0 ? 1 : 0 ? 2 : 3), 0, 0), "\n")                 // expect: 3
#debug concat(str((1 ? 2 : 3) * 10, 0, 0), "\n")                    // expect: 20
#debug concat(str((0 ? 1 : 2 + 3), 0, 0), "\n")                     // expect: 5
#declare V = (3 < 2 ? <1, 2, 3> : <5, 6, 7>);
#debug concat(vstr(3, V, ",", 0, 0), "\n")                          // expect: 5,6,7
