#version 3.7;
// pow and sqrt.
#macro P(Label, V) #debug concat(Label, " = ", str(V, 0, 10), "\n") #end
P("pow(2,10)", pow(2, 10))        // expect: pow(2,10) = 1024.0000000000
P("pow(2,-1)", pow(2, -1))        // expect: pow(2,-1) = 0.5000000000
P("pow(9,0.5)", pow(9, 0.5))      // expect: pow(9,0.5) = 3.0000000000
P("pow(-2,3)", pow(-2, 3))        // expect: pow(-2,3) = -8.0000000000
P("pow(10,0)", pow(10, 0))        // expect: pow(10,0) = 1.0000000000
P("pow(1.5,2.5)", pow(1.5, 2.5))  // expect: pow(1.5,2.5) = 2.7556759606
P("sqrt(2)", sqrt(2))             // expect: sqrt(2) = 1.4142135624
P("sqrt(16)", sqrt(16))           // expect: sqrt(16) = 4.0000000000
P("sqrt(0)", sqrt(0))             // expect: sqrt(0) = 0.0000000000
