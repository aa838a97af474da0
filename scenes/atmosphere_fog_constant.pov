// Constant fog (fog_type 1): objects fade into the fog colour with distance (e^-1 left at `distance`);
// the colour's filter tints what shows through and its transmit is the least that does. Rays that hit
// nothing take the full fog; reflected rays are fogged on their own way too.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 1, 0> }
light_source { <5, 10, -5> color rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
fog { distance 12 color rgbft <0.8, 0.85, 0.9, 0.3, 0.1> }
#for (I, 0, 5)
  sphere { <-3 + 1.6 * I, 1, 2 * I>, 1 pigment { rgb <1, 0.4 + 0.1 * I, 0.2> } }
#end
sphere { <1.5, 0.6, -1.5>, 0.6 pigment { rgb 0.1 } finish { reflection 0.8 } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 scale 2 } }
