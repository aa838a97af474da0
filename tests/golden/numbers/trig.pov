#version 3.7;
// Trigonometric functions work in radians; degrees() and radians() convert.
#macro P(Label, V) #debug concat(Label, " = ", str(V, 0, 10), "\n") #end
P("sin(pi/6)", sin(pi / 6))          // expect: sin(pi/6) = 0.5000000000
P("cos(pi/3)", cos(pi / 3))          // expect: cos(pi/3) = 0.5000000000
P("cos(pi)", cos(pi))                // expect: cos(pi) = -1.0000000000
P("tan(pi/4)", tan(pi / 4))          // expect: tan(pi/4) = 1.0000000000
P("sin(1)", sin(1))                  // expect: sin(1) = 0.8414709848
P("asin(1)", asin(1))                // expect: asin(1) = 1.5707963268
P("acos(0.5)", acos(0.5))            // expect: acos(0.5) = 1.0471975512
P("atan(1)", atan(1))                // expect: atan(1) = 0.7853981634
P("atan2(1,1)", atan2(1, 1))         // expect: atan2(1,1) = 0.7853981634
P("atan2(1,0)", atan2(1, 0))         // expect: atan2(1,0) = 1.5707963268
P("atan2(-1,-1)", atan2(-1, -1))     // expect: atan2(-1,-1) = -2.3561944902
P("sinh(1)", sinh(1))                // expect: sinh(1) = 1.1752011936
P("cosh(1)", cosh(1))                // expect: cosh(1) = 1.5430806348
P("tanh(0.5)", tanh(0.5))            // expect: tanh(0.5) = 0.4621171573
P("asinh(1)", asinh(1))              // expect: asinh(1) = 0.8813735870
P("acosh(2)", acosh(2))              // expect: acosh(2) = 1.3169578969
P("atanh(0.5)", atanh(0.5))          // expect: atanh(0.5) = 0.5493061443
P("degrees(pi)", degrees(pi))        // expect: degrees(pi) = 180.0000000000
P("radians(90)", radians(90))        // expect: radians(90) = 1.5707963268
P("degrees(1)", degrees(1))          // expect: degrees(1) = 57.2957795131
