#version 3.7;
// Relational operators give 1 or 0; = and != compare with a tolerance of 1e-10; relational
// operators share one precedence and associate to the left.
#macro P(Label, Value) #debug concat(Label, " -> ", str(Value, 0, 0), "\n") #end
P("1 < 2", (1 < 2))           // expect: 1 < 2 -> 1
P("2 < 1", (2 < 1))           // expect: 2 < 1 -> 0
P("2 <= 2", (2 <= 2))         // expect: 2 <= 2 -> 1
P("3 <= 2", (3 <= 2))         // expect: 3 <= 2 -> 0
P("3 > 2", (3 > 2))           // expect: 3 > 2 -> 1
P("2 > 2", (2 > 2))           // expect: 2 > 2 -> 0
P("2 >= 2", (2 >= 2))         // expect: 2 >= 2 -> 1
P("1 >= 2", (1 >= 2))         // expect: 1 >= 2 -> 0
P("2 = 2", (2 = 2))           // expect: 2 = 2 -> 1
P("2 = 3", (2 = 3))           // expect: 2 = 3 -> 0
P("2 != 3", (2 != 3))         // expect: 2 != 3 -> 1
P("2 != 2", (2 != 2))         // expect: 2 != 2 -> 0
P("1 = 1+1e-11", (1 = 1 + 1e-11))     // expect: 1 = 1+1e-11 -> 1
P("1 != 1+1e-11", (1 != 1 + 1e-11))   // expect: 1 != 1+1e-11 -> 0
P("1 = 1+1e-9", (1 = 1 + 1e-9))       // expect: 1 = 1+1e-9 -> 0
P("3 > 2 > 1", (3 > 2 > 1))           // expect: 3 > 2 > 1 -> 0
P("1 < 2 = 1", (1 < 2 = 1))           // expect: 1 < 2 = 1 -> 1
P("1+1 = 2", (1 + 1 = 2))             // expect: 1+1 = 2 -> 1
