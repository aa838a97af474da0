// Fog fills only the way of rays that are inside no solid object: through the non-hollow glass
// sphere (left) the fog stops, through the hollow one (right) it goes on. The camera stands inside a
// non-hollow glass box, so its rays start inside it: no fog until they leave it, and bent as they do.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 1, 0> }
light_source { <5, 10, -5> color rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
fog { distance 6 color rgb <0.8, 0.85, 0.9> }
box { <-3, 1.2, -6>, <3, 4, -4.5> pigment { rgbf <0.9, 1, 0.9, 0.95> } interior { ior 1.2 } }
sphere { <-1.3, 1, 1>, 1 pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.3 } }
sphere { <1.3, 1, 1>, 1 pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.3 } hollow }
sphere { <0, 1, 6>, 1 pigment { rgb <1, 0.4, 0.2> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 scale 2 } }
