#version 3.7;
// Everything of the texture grammar can be declared and used again, and none of it is an error.
#declare CM = color_map { [0 rgb 0] [0.5, rgb <1, 0, 0>] [0.5 0.8 color rgb 1 color rgb <0, 0, 1>] }
#declare PM = pigment_map { [0 checker rgb 1, rgb 0 scale 0.1] [1 color rgb 1] }
#declare SM = slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] }
#declare NM = normal_map { [0 bumps 0.3] [1 dents 0.2 scale 0.1] }
#declare TM = texture_map { [0 pigment { rgb 1 }] [1 pigment { rgb 0 } finish { phong 1 }] }
#declare P = pigment { marble turbulence 0.5 octaves 4 lambda 2.5 omega 0.4 color_map { CM } scale 3 }
#declare N = normal { gradient x slope_map { SM } warp { repeat x flip x } }
#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <1, 1, 1, 0.5> } normal { N } }
#declare U = texture { bozo texture_map { TM } scale 2 }
#declare I = interior { ior 1.5 dispersion 1.02 fade_distance 2 fade_power 1001 fade_color rgb 0.5
                        media { absorption rgb 0.2 density { spherical density_map { [0 rgb 0] [1 rgb 1] } } } }
#declare M = material { texture { T } interior { I } }
#declare D = density { crackle form <1, 0, 0> metric 1 offset 0.2 solid }
#declare F = finish { irid { 0.3 thickness 0.4 turbulence 0.5 } subsurface { translucency 0.1 } }
#declare X = pigment { julia <0.3, 0.4>, 30 exponent 3 interior 1, 0.5 exterior 2, 0.3 color_map { CM } }
#declare Y = texture { tiles { texture { T } tile2 texture { pigment { rgb 1 } } } }
#declare Z = pigment { brick rgb 1, rgb <1, 0, 0> brick_size <2, 1, 1> mortar 0.1 }
#debug "declared\n"  // expect: declared
