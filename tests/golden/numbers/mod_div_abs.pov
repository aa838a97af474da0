#version 3.7;
// mod keeps the sign of the dividend (like C's fmod); div is the truncated quotient; abs.
#macro P(A, B) #debug concat("mod(", str(A, 0, 1), ",", str(B, 0, 1), ")=", str(mod(A, B), 0, 2), "  div=", str(div(A, B), 0, 0), "\n") #end
P(7, 3)           // expect: mod(7.0,3.0)=1.00  div=2
P(-7, 3)          // expect: mod(-7.0,3.0)=-1.00  div=-2
P(7, -3)          // expect: mod(7.0,-3.0)=1.00  div=-2
P(-7, -3)         // expect: mod(-7.0,-3.0)=-1.00  div=2
P(7.5, 2)         // expect: mod(7.5,2.0)=1.50  div=3
P(1, 4)           // expect: mod(1.0,4.0)=1.00  div=0
#debug concat(str(abs(-3.5), 0, 1), " ", str(abs(2), 0, 0), " ", str(abs(0), 0, 0), "\n")   // expect: 3.5 2 0
