// bump_map: a picture's values taken as heights, as data (no gamma decoding unless the scene names the
// file's gamma), its grey by default and, with use_index, a palette picture's stored indices (the
// mandelbrot of bumpmap_.png repeats white in fifteen palette entries).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0, 0> }
light_source { <-3, 4, -10> color rgb 1 }
#declare Wall = finish { ambient 0.1 diffuse 0.8 specular 0.4 }
box { <-2.6, -1.9, 0>, <-0.1, 1.9, 1>
  pigment { rgb 1 }
  normal { bump_map { png "bumpmap_.png" bump_size 4 interpolate 2 } scale <2.5, 3.8, 1> translate <-2.6, -1.9, 0> }
  finish { Wall }
}
box { <0.1, -1.9, 0>, <2.6, 1.9, 1>
  pigment { rgb 1 }
  normal { bump_map { png "bumpmap_.png" use_index bump_size 0.03 } scale <2.5, 3.8, 1> translate <0.1, -1.9, 0> }
  finish { Wall }
}
sphere { <0, -1.2, -1>, 0.6
  pigment { rgb <1, 0.8, 0.6> }
  normal { bump_map { png "image_map_tiles.png" bump_size 2 interpolate 2 } translate -0.5 scale 0.4 }
  finish { Wall }
}
