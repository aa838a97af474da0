#version 3.7;
// & and | are logical (operands become 0 or 1) and share one precedence, evaluated left to right;
// ! is unary; relational operators bind tighter than & and |.
#macro P(Label, Value) #debug concat(Label, " -> ", str(Value, 0, 0), "\n") #end
P("1 & 1", (1 & 1))               // expect: 1 & 1 -> 1
P("1 & 0", (1 & 0))               // expect: 1 & 0 -> 0
P("0 | 0", (0 | 0))               // expect: 0 | 0 -> 0
P("0 | 1", (0 | 1))               // expect: 0 | 1 -> 1
P("5 & 3", (5 & 3))               // expect: 5 & 3 -> 1
P("2 | 0", (2 | 0))               // expect: 2 | 0 -> 1
P("!0", (!0))                     // expect: !0 -> 1
P("!7", (!7))                     // expect: !7 -> 0
P("!!7", (!!7))                   // expect: !!7 -> 1
P("1 | 0 & 0", (1 | 0 & 0))       // expect: 1 | 0 & 0 -> 0
P("0 & 0 | 1", (0 & 0 | 1))       // expect: 0 & 0 | 1 -> 1
P("1 | (0 & 0)", (1 | (0 & 0)))   // expect: 1 | (0 & 0) -> 1
P("1 < 2 & 3 < 4", (1 < 2 & 3 < 4))   // expect: 1 < 2 & 3 < 4 -> 1
P("!(1 < 2) | 2 = 2", (!(1 < 2) | 2 = 2))   // expect: !(1 < 2) | 2 = 2 -> 1
P("-1 & 1", (-1 & 1))             // expect: -1 & 1 -> 1
