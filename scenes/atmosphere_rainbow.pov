// A rainbow: its colour map laid across `width` degrees from `angle` around `direction`, cut to
// arc_angle and fading out from falloff_angle; over the sky and, dimmed by `distance`, over the ground.
// Filtering entries tint what lies behind, transmitting ones let it through.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -10> look_at <0, 8, 30> angle 90 }
light_source { <-20, 30, -30> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
rainbow {
  angle 42.5
  width 5
  distance 40
  direction <-0.2, -0.2, 1>
  arc_angle 120
  falloff_angle 30
  color_map {
    [0.000 color rgbt <1.0, 0.5, 1.0, 1.0>]
    [0.100 color rgbf <1.0, 0.5, 1.0, 0.8>]
    [0.214 color rgbt <0.5, 0.5, 1.0, 0.5>]
    [0.328 color rgbf <0.2, 0.2, 1.0, 0.8>]
    [0.442 color rgbt <0.2, 1.0, 1.0, 0.5>]
    [0.556 color rgbf <0.2, 1.0, 0.2, 0.8>]
    [0.670 color rgbt <1.0, 1.0, 0.2, 0.5>]
    [0.784 color rgbf <1.0, 0.5, 0.2, 0.8>]
    [0.900 color rgbt <1.0, 0.2, 0.2, 0.5>]
    [1.000 color rgbt <1.0, 0.2, 0.2, 1.0>]
  }
}
plane { y, 0 pigment { rgb <0.3, 0.5, 0.2> } }
sphere { <6, 2, 20>, 2 pigment { rgb <0.8, 0.3, 0.3> } }
