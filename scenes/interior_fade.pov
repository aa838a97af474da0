// Light fading inside transparent objects: interior fade_distance and fade_power, with fade_color
// (what the light fades to) and without it (to black); fade_power 2, 1, and 1001 (POV-Ray's
// exponential fading for powers of 1000 and above); ior 1 on the wedge so only the fading shows.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> angle 50 }
light_source { <-3, 9, -8> color rgb 1 }
background { color rgb <0.35, 0.45, 0.6> }
plane { y, 0 pigment { color rgb 0.9 } }
box { <-5, 0, 2.5>, <5, 3, 2.6> pigment { gradient x color_map { [0 rgb 0.95] [0.5 rgb 0.95] [0.5 rgb 0.2] [1 rgb 0.2] } scale 0.8 } }
sphere { <-2.2, 1, 0>, 1
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.0 fade_distance 0.5 fade_power 2 fade_color rgb <1, 0.3, 0.1> }
}
// A wedge: thin at the left, 1.6 thick at the right.
intersection {
  box { <-0.8, 0, -0.8>, <0.8, 2, 0.8> }
  plane { <-1, 0, 2>, 0.4 }
  pigment { color rgbt <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 }
  interior { fade_distance 1 fade_power 1 }
  translate <0.2, 0, 0>
}
sphere { <2.4, 0.9, 0>, 0.9
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.3 fade_distance 0.6 fade_power 1001 fade_color rgb <0.2, 0.5, 1> }
}
