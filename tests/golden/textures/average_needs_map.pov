#version 3.7;
// average blends the entries of its map, so it needs one.
#declare P = pigment { average }  // expect error: 3:24 map
