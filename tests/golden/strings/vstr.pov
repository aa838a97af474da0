#version 3.7;
// vstr(N, V, Separator, L, P): N (clipped to 2..5) components of V, each formatted as str(x, L, P).
// Missing components print as 0, also when V is a float (the manual's "1.0, 1.0" is not what 3.7 does).
#macro S(Text) #debug concat("[", Text, "]\n") #end
S(vstr(2, <1, 2>, ", ", 0, 1))               // expect: [1.0, 2.0]
S(vstr(5, <1, 2, 3, 4, 5>, ", ", 0, 1))      // expect: [1.0, 2.0, 3.0, 4.0, 5.0]
S(vstr(3, <1, 2>, ", ", 0, 1))               // expect: [1.0, 2.0, 0.0]
S(vstr(5, <1, 2, 3>, ", ", 0, 1))            // expect: [1.0, 2.0, 3.0, 0.0, 0.0]
S(vstr(1, <1, 2>, ", ", 0, 1))               // expect: [1.0, 2.0]
S(vstr(7, <1, 2, 3, 4, 5>, ", ", 0, 1))      // expect: [1.0, 2.0, 3.0, 4.0, 5.0]
S(vstr(2, 1, ", ", 0, 1))                    // expect: [1.0, 0.0]
S(vstr(3, 5, "/", 0, 0))                     // expect: [5/0/0]
S(vstr(3, <1.5, -2.25, 3>, "", 6, 2))        // expect: [  1.50 -2.25  3.00]
S(vstr(3, <1, 2, 3>, " | ", -4, 0))          // expect: [0001 | 0002 | 0003]
S(vstr(3, <1/3, 2/3, 1>, ",", 0, -1))        // expect: [0.333333,0.666667,1.000000]
S(vstr(3, x, ",", 0, 0))                     // expect: [1,0,0]
