// Included by include_with_error.pov: the message must name this file and the chain.
#declare A = 1;
sphere { <0, 0, 0>, A pigment { color rgb <1, 0, 0> } Bogus }
