#version 3.7;
// int truncates toward zero, floor rounds down, ceil rounds up.
#macro P(A) #debug concat(str(A, 5, 1), ": int ", str(int(A), 0, 0), " floor ", str(floor(A), 0, 0), " ceil ", str(ceil(A), 0, 0), "\n") #end
P(2.7)        // expect:   2.7: int 2 floor 2 ceil 3
P(-2.7)       // expect:  -2.7: int -2 floor -3 ceil -2
P(2.5)        // expect:   2.5: int 2 floor 2 ceil 3
P(-2.5)       // expect:  -2.5: int -2 floor -3 ceil -2
P(3)          // expect:   3.0: int 3 floor 3 ceil 3
P(-3)         // expect:  -3.0: int -3 floor -3 ceil -3
P(0.1)        // expect:   0.1: int 0 floor 0 ceil 1
P(-0.1)       // expect:  -0.1: int 0 floor -1 ceil -0
