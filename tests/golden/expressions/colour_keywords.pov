#version 3.7;
global_settings { assumed_gamma 1.0 }
// Colours have five components (red, green, blue, filter, transmit); rgb, rgbf, rgbt and rgbft
// fill them from 3, 4, 4 and 5 component vectors; the keyword form sets single components; srgb
// converts from sRGB to linear.
#macro P(Label, C) #debug concat(Label, ": ", vstr(5, C, " ", 0, 3), "\n") #end
P("rgb <1,0.5,0.2>", rgb <1, 0.5, 0.2>)                    // expect: rgb <1,0.5,0.2>: 1.000 0.500 0.200 0.000 0.000
P("rgbf <1,2,3,4>", rgbf <1, 2, 3, 4>)                      // expect: rgbf <1,2,3,4>: 1.000 2.000 3.000 4.000 0.000
P("rgbt <1,2,3,4>", rgbt <1, 2, 3, 4>)                      // expect: rgbt <1,2,3,4>: 1.000 2.000 3.000 0.000 4.000
P("rgbft <1,2,3,4,5>", rgbft <1, 2, 3, 4, 5>)               // expect: rgbft <1,2,3,4,5>: 1.000 2.000 3.000 4.000 5.000
P("rgb 0.5", rgb 0.5)                                       // expect: rgb 0.5: 0.500 0.500 0.500 0.000 0.000
P("color red 1 green 0.5", color red 1 green 0.5)          // expect: color red 1 green 0.5: 1.000 0.500 0.000 0.000 0.000
P("colour blue 1 transmit 0.3", colour blue 1 transmit 0.3) // expect: colour blue 1 transmit 0.3: 0.000 0.000 1.000 0.000 0.300
P("color filter 0.7 red 0.1", color filter 0.7 red 0.1)    // expect: color filter 0.7 red 0.1: 0.100 0.000 0.000 0.700 0.000
#declare Base = rgb <0.2, 0.4, 0.6>;
P("Base red 0.9", color Base red 0.9)                       // expect: Base red 0.9: 0.900 0.400 0.600 0.000 0.000
P("rgb <1,1,1> filter 0.5", color rgb <1, 1, 1> filter 0.5) // expect: rgb <1,1,1> filter 0.5: 1.000 1.000 1.000 0.500 0.000
P("srgb <0.5,0.5,0.5>", srgb <0.5, 0.5, 0.5>)               // expect: srgb <0.5,0.5,0.5>: 0.214 0.214 0.214 0.000 0.000
P("srgb <0.2,0.3,0.4> transmit 0.5", srgb <0.2, 0.3, 0.4> transmit 0.5)   // expect: srgb <0.2,0.3,0.4> transmit 0.5: 0.033 0.073 0.133 0.000 0.500
P("srgbt <0.2,0.3,0.4,0.5>", srgbt <0.2, 0.3, 0.4, 0.5>)    // expect: srgbt <0.2,0.3,0.4,0.5>: 0.033 0.073 0.133 0.000 0.500
P("srgbf <1,0,0.04,0.5>", srgbf <1, 0, 0.04, 0.5>)          // expect: srgbf <1,0,0.04,0.5>: 1.000 0.000 0.003 0.500 0.000
P("srgbft <0.5,0.5,0.5,0.1,0.2>", srgbft <0.5, 0.5, 0.5, 0.1, 0.2>)   // expect: srgbft <0.5,0.5,0.5,0.1,0.2>: 0.214 0.214 0.214 0.100 0.200
