// Reflection in its three forms: a float, a colour, and the block form with fresnel (through the
// interior's ior), falloff, exponent and metallic; conserve_energy; rays that escape see the
// background colour.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -8> look_at <0, 0.9, 0> }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9, color rgb <0.2, 0.25, 0.3> } }
box { <-9, 0, 3.5>, <9, 4.5, 3.7> pigment { color rgb <0.9, 0.6, 0.2> } }
#declare Dark = pigment { color rgb <0.1, 0.1, 0.12> };
sphere { <-3.3, 1, 0>, 1 pigment { Dark } finish { reflection 0.6 } }
sphere { <-1.1, 1, 0>, 1 pigment { Dark } finish { reflection rgb <0.9, 0.4, 0.1> } }
sphere { < 1.1, 1, 0>, 1 pigment { Dark }
  finish { reflection { 0.02, 1 fresnel on } }
  interior { ior 1.5 }
}
sphere { < 3.3, 1, 0>, 1 pigment { color rgb <0.9, 0.7, 0.2> }
  finish { diffuse 0.6 reflection { 0.1, 0.9 falloff 2 exponent 0.7 metallic 0.8 } }
}
sphere { <-2.2, 0.45, -2.2>, 0.45 pigment { color rgb <0.8, 0.2, 0.2> }
  finish { diffuse 0.9 reflection 0.5 conserve_energy }
}
sphere { < 2.2, 0.45, -2.2>, 0.45 pigment { color rgb <0.8, 0.2, 0.2> }
  finish { diffuse 0.9 reflection 0.5 }
}
