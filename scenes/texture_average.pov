#version 3.7;
// texture { average texture_map }: every texture of the map at once, by its weight, lit and in the
// shadow a filtering average casts.
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> }
light_source { <-3, 8, -6> rgb 1 }
plane { y, 0 pigment { rgb 0.8 } }
box { <-2.5, 0, -0.5>, <-0.5, 2, 0.5>
  texture { average texture_map {
    [3 pigment { checker rgb <1, 0.2, 0.2> rgb 1 scale 0.5 } finish { phong 1 }]
    [1 pigment { radial frequency 8 color_map { [0 rgb <0, 0, 1>] [1 rgb <0, 1, 0>] } } finish { ambient 0.3 } rotate x * 90]
  } } }
sphere { <1.5, 1, 0>, 1
  texture { average texture_map {
    [pigment { rgbf <1, 1, 0.2, 0.8> }]
    [pigment { gradient y color_map { [0 rgb <0.2, 0.4, 1>] [1 rgbt <1, 1, 1, 0.6>] } } finish { specular 0.8 }]
  } } }
