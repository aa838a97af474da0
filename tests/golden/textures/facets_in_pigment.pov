#version 3.7;
// facets is a normal pattern only.
#declare P = pigment { facets }  // expect error: 3:24 normal
