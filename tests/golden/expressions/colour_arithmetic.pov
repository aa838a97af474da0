#version 3.7;
// Colour expressions work per component on all five components. A colour keyword (rgb, color ...)
// applies to the whole expression after it and cannot stand inside an expression, a 3-component
// vector widens to five components with zeros, a float to five copies of itself.
#macro P(Label, C) #debug concat(Label, ": ", vstr(5, C, " ", 0, 3), "\n") #end
#declare My = rgbft <0.2, 0.4, 0.6, 0.1, 0.3>;
P("My*0.5", My * 0.5)                                   // expect: My*0.5: 0.100 0.200 0.300 0.050 0.150
P("My+0.1", My + 0.1)                                   // expect: My+0.1: 0.300 0.500 0.700 0.200 0.400
P("My*<1,2,3>", My * <1, 2, 3>)                         // expect: My*<1,2,3>: 0.200 0.800 1.800 0.000 0.000
P("My+<1,1,1>", My + <1, 1, 1>)                         // expect: My+<1,1,1>: 1.200 1.400 1.600 0.100 0.300
P("My-My", My - My)                                     // expect: My-My: 0.000 0.000 0.000 0.000 0.000
P("rgb <1,0.5,0.2>*0.9", rgb <1, 0.5, 0.2> * 0.9)       // expect: rgb <1,0.5,0.2>*0.9: 0.900 0.450 0.180 0.000 0.000
P("rgb x+y", rgb x + y)                                 // expect: rgb x+y: 1.000 1.000 0.000 0.000 0.000
P("color 0.4", color 0.4)                               // expect: color 0.4: 0.400 0.400 0.400 0.400 0.400
P("color My red 0.9", color My red 0.9)                 // expect: color My red 0.9: 0.900 0.400 0.600 0.100 0.300
P("color My*2 blue 0", color My * 2 blue 0)             // expect: color My*2 blue 0: 0.400 0.800 0.000 0.200 0.600
#declare Lighter = My * 2;
#debug concat("Lighter.blue=", str(Lighter.blue, 0, 2), " Lighter.transmit=",
              str(Lighter.transmit, 0, 2), "\n")        // expect: Lighter.blue=1.20 Lighter.transmit=0.60
#declare White = rgb 1;
#declare Mixed = (My + White) / 2;
P("(My + White)/2", Mixed)                              // expect: (My + White)/2: 0.600 0.700 0.800 0.050 0.150
