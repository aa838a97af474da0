// image_map: a PPM picture (linear, as POV-Ray 3.7.0 reads Netpbm files) repeating across a wall, and
// projected along z onto spheres: bilinear, bicubic, the same picture as PNG (sRGB) with normalised
// distance, and with a gamma given for the file.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0, 0> }
light_source { <0, 0, -10> color rgb 1 }
#declare Tiles = pigment { image_map { ppm "image_map_tiles.ppm" } }
plane { z, 2
  pigment { Tiles scale <1.5, 1, 1> translate <-0.3, -0.2, 0> }
  finish { ambient 0.3 diffuse 0.7 }
}
sphere { 0, 0.7
  pigment { image_map { ppm "image_map_tiles.ppm" interpolate 2 } translate -0.5 scale 1.4 }
  finish { ambient 0.3 diffuse 0.7 }
  translate <-1.6, 0.3, 0>
}
sphere { 0, 0.7
  pigment { image_map { ppm "image_map_tiles.ppm" interpolate 4 } translate -0.5 scale 1.4 }
  finish { ambient 0.3 diffuse 0.7 }
  translate <0, 0.3, 0>
}
sphere { 0, 0.7
  pigment { image_map { png "image_map_tiles.png" interpolate 4 } translate -0.5 scale 1.4 }
  finish { ambient 0.3 diffuse 0.7 }
  translate <1.6, 0.3, 0>
}
sphere { 0, 0.5
  pigment { image_map { "image_map_tiles.ppm" gamma 2.2 } translate -0.5 }
  finish { ambient 0.3 diffuse 0.7 }
  translate <0, -1.3, 0>
}
