// Shadows of opaque and of see-through objects: an opaque box casts a black shadow; spheres and a
// slab with filtering (rgbf), transmitting (rgbt) and both (rgbft) pigments let coloured or grey
// light through onto the floor; ior 1 throughout, so rays pass through unbent.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -7> look_at <0, 0.3, 0.5> angle 55 }
light_source { <-3, 7, 3> color rgb 1 }
background { color rgb <0.3, 0.35, 0.4> }
plane { y, 0 pigment { color rgb 0.9 } }
box { <-3.6, 0, 1.2>, <-2.4, 1.2, 2.4> pigment { color rgb <0.6, 0.6, 0.7> } }
sphere { <-1.6, 0.8, -1>, 0.7 pigment { color rgbf <1, 0.2, 0.2, 0.8> } }
sphere { < 0.4, 0.8, -1>, 0.7 pigment { color rgbt <0.2, 0.3, 1, 0.6> } }
sphere { < 2.4, 0.8, -1>, 0.7 pigment { color rgbft <0.2, 1, 0.3, 0.5, 0.3> } }
box { <-0.5, 0.8, 1>, <2.5, 0.9, 2.5> pigment { color rgbf <1, 0.8, 0.1, 1> } }
