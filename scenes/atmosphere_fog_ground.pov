// Ground fog (fog_type 2): full below fog_offset, thinning out above it over fog_alt, with turbulence
// (octaves, turb_depth); a second, constant fog adds to it.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> }
light_source { <5, 10, -5> color rgb 1 }
background { rgb <0.3, 0.4, 0.7> }
fog {
  fog_type 2
  distance 4
  color rgb <0.9, 0.9, 0.95>
  fog_offset 0.5
  fog_alt 0.8
  turbulence 0.4
  octaves 5
  turb_depth 0.3
}
fog { distance 60 color rgb <0.6, 0.5, 0.4> }
#for (I, 0, 4)
  box { <-2.5 + 1.2 * I, 0, 3 * I>, <-1.7 + 1.2 * I, 1 + 0.6 * I, 3 * I + 0.8> pigment { rgb <0.3, 0.6, 1 - 0.2 * I> } }
#end
plane { y, 0 pigment { checker rgb 0.8 rgb 0.25 scale 1.5 } }
