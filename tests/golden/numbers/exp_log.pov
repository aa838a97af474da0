#version 3.7;
// exp, ln (natural logarithm) and log (base 10).
#macro P(Label, V) #debug concat(Label, " = ", str(V, 0, 10), "\n") #end
P("exp(0)", exp(0))          // expect: exp(0) = 1.0000000000
P("exp(1)", exp(1))          // expect: exp(1) = 2.7182818285
P("exp(-2)", exp(-2))        // expect: exp(-2) = 0.1353352832
P("ln(exp(3))", ln(exp(3)))  // expect: ln(exp(3)) = 3.0000000000
P("ln(10)", ln(10))          // expect: ln(10) = 2.3025850930
P("log(1000)", log(1000))    // expect: log(1000) = 3.0000000000
P("log(2)", log(2))          // expect: log(2) = 0.3010299957
P("log(1)", log(1))          // expect: log(1) = 0.0000000000
