// Emitting media with densities: a rotated hollow box holding two media (a spherical glow and a
// gradient band, each with its own colour_map), the densities moving with the box; an opaque
// sphere inside the medium.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -6> look_at 0 angle 45 }
light_source { <5, 8, -4> rgb 1 }
background { rgb <0.05, 0.05, 0.1> }
box { -1.5, 1.5 pigment { rgbf 1 } hollow
  interior {
    media { emission 0.6 density { spherical color_map { [0 rgb 0] [0.5 rgb <1, 0.5, 0>] [1 rgb 1] } scale 1.5 } }
    media { emission <0.1, 0.3, 0.6> samples 4 density { gradient y color_map { [0 rgb 0] [0.5 rgb 1] [1 rgb 0] } scale 3 translate -1.5*y } }
  }
  rotate <20, 30, 0>
}
sphere { <0.4, -0.3, -0.4>, 0.35 pigment { rgb <0.2, 0.8, 0.3> } }
