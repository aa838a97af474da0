#version 3.7;
// vrotate(V, Angles) rotates about x, then y, then z by degrees; vaxis_rotate(V, Axis, Degrees)
// rotates about an arbitrary axis. Results are rounded to 6 decimals; the chosen angles keep every
// component away from zero so that rounding noise cannot flip a sign.
#macro P(Label, V) #debug concat(Label, " = <", vstr(3, V, ", ", 0, 6), ">\n") #end
P("vrotate(<1,2,3>,<30,0,0>)", vrotate(<1, 2, 3>, <30, 0, 0>))        // expect: vrotate(<1,2,3>,<30,0,0>) = <1.000000, 0.232051, 3.598076>
P("vrotate(<1,2,3>,<0,30,0>)", vrotate(<1, 2, 3>, <0, 30, 0>))        // expect: vrotate(<1,2,3>,<0,30,0>) = <2.366025, 2.000000, 2.098076>
P("vrotate(<1,2,3>,<0,0,30>)", vrotate(<1, 2, 3>, <0, 0, 30>))        // expect: vrotate(<1,2,3>,<0,0,30>) = <-0.133975, 2.232051, 3.000000>
P("vrotate(<1,2,3>,<10,20,30>)", vrotate(<1, 2, 3>, <10, 20, 30>))    // expect: vrotate(<1,2,3>,<10,20,30>) = <1.067425, 2.289059, 2.760581>
P("vrotate(<1,1,1>,<-45,60,15>)", vrotate(<1, 1, 1>, <-45, 60, 15>))  // expect: vrotate(<1,1,1>,<-45,60,15>) = <0.116938, 1.495435, -0.866025>
P("vaxis_rotate(<1,2,3>,z,30)", vaxis_rotate(<1, 2, 3>, z, 30))       // expect: vaxis_rotate(<1,2,3>,z,30) = <-0.133975, 2.232051, 3.000000>
P("vaxis_rotate(<1,2,3>,<1,1,0>,40)", vaxis_rotate(<1, 2, 3>, <1, 1, 0>, 40))   // expect: vaxis_rotate(<1,2,3>,<1,1,0>,40) = <2.480536, 0.519464, 2.752653>
P("vaxis_rotate(<3,1,2>,<2,-1,5>,-75)", vaxis_rotate(<3, 1, 2>, <2, -1, 5>, -75))   // expect: vaxis_rotate(<3,1,2>,<2,-1,5>,-75) = <2.752110, -2.051656, 1.488825>
#debug concat("length kept: ", str(vlength(vaxis_rotate(<3, 1, 2>, <2, -1, 5>, -75)), 0, 6), "\n")   // expect: length kept: 3.741657
