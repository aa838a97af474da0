#version 3.7;
// Float literals: integers, decimals with or without leading or trailing digits, exponents.
#macro P(Label, V) #debug concat(Label, " = ", str(V, 0, 6), "\n") #end
P("42", 42)          // expect: 42 = 42.000000
P("3.25", 3.25)      // expect: 3.25 = 3.250000
P(".5", .5)          // expect: .5 = 0.500000
P("5.", 5.)          // expect: 5. = 5.000000
P("1e3", 1e3)        // expect: 1e3 = 1000.000000
P("1.5E-2", 1.5E-2)  // expect: 1.5E-2 = 0.015000
P("2e+2", 2e+2)      // expect: 2e+2 = 200.000000
P("007", 007)        // expect: 007 = 7.000000
P("-.25", -.25)      // expect: -.25 = -0.250000
