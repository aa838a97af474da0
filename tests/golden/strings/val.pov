#version 3.7;
// val(S) reads a float from the start of S, like C's atof.
#macro P(Text) #debug concat("val(\"", Text, "\") = ", str(val(Text), 0, 3), "\n") #end
P("123.45")      // expect: val("123.45") = 123.450
P("-1e3")        // expect: val("-1e3") = -1000.000
P("  42")        // expect: val("  42") = 42.000
P("3abc")        // expect: val("3abc") = 3.000
P("abc")         // expect: val("abc") = 0.000
P(".5")          // expect: val(".5") = 0.500
P("+7")          // expect: val("+7") = 7.000
P("")            // expect: val("") = 0.000
#debug concat(str(val(str(2.5, 0, 2)) * 2, 0, 1), "\n")   // expect: 5.0
