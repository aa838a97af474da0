// A scene before 3.7 that sets assumed_gamma takes an image that names no gamma as already in the
// working gamma (POV-Ray's AssumedGamma36 mode); one that names its gamma is converted.
#version 3.6;
global_settings { assumed_gamma 2.2 }
camera { location <0, 0, -4> look_at 0 }
light_source { <-3, 4, -5> rgb 1 }
plane { z, 1 pigment { image_map { png "image_map_tiles.png" } translate -0.5 scale 2.5 translate x * -1.3 }
  finish { ambient 0.4 diffuse 0.8 } }
sphere { <1.4, 0, 0>, 1 pigment { image_map { png "image_map_tiles.png" gamma 1.8 map_type 1 } }
  finish { ambient 0.2 diffuse 0.8 specular 0.4 } }
