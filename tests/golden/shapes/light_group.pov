#version 3.7;
// light_group { OBJECTS LIGHTS [transformations] [global_lights [B]] [photons { }] }: a name is a
// child (no copy), and it takes no texture.
#declare S = sphere { 0, 1 }
#declare G = light_group { S S translate x global_lights photons { collect off } scale <1, 2, 3> }
#debug concat(vstr(3, min_extent(G), ",", 0, 3), " ", vstr(3, max_extent(G), ",", 0, 3), "\n")   // expect: 0.000,-2.000,-3.000 2.000,2.000,3.000
#declare H = light_group { sphere { 0, 1 } light_source { 0, 1 } global_lights off scale 2 }
#debug "read\n"   // expect: read
#declare B = light_group { S pigment { rgb 1 } }   // expect error: 9:30
