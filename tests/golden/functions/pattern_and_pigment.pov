#version 3.7;
// function { pattern { ... } } gives the pattern's value (warps, frequency, wave, no map) and
// function { pigment { ... } } the pigment's colour; user functions and expressions call them.
#declare Bozo = function { pattern { bozo scale <7, 1, 2> } }
#declare Bumps = function { pattern { bumps scale 0.2 } }
#declare Waves = function { pattern { gradient x frequency 2 sine_wave } }
#declare Mix = function { Bozo(x, y, z) * 0.5 + Bumps(x, y, z) }
#declare Paint = function { pigment { gradient x color_map { [0 rgb 0] [1 rgbt <1, 0.5, 0.25, 0.4>] } } }
#macro P(Name, V) #debug concat(Name, " ", str(V, 0, 6), "\n") #end
P("bozo", Bozo(0.3, 0.2, 0.1))   // expect: bozo 0.267616
P("bozo", Bozo(-1.7, 2.25, 0.6))   // expect: bozo 0.419769
P("bumps", Bumps(5.5, -3.1, 12.2))   // expect: bumps 0.524343
P("waves", Waves(0.1, 0, 0))   // expect: waves 0.975528
P("mix", Mix(0.01, 0.02, -0.4))   // expect: mix 0.874696
#declare C = Paint(0.5, 0, 0);
#debug concat("paint ", vstr(5, C, ",", 0, 3), "\n")   // expect: paint 0.500,0.250,0.125,0.000,0.200
P("paint green", Paint(0.25, 0, 0).green)   // expect: paint green 0.125000
