// uv_mapping: textures looked up at the surface's (u, v) instead of the point. A mesh2 with
// uv_vectors wears an image_map stretched over its two triangles (the uvs run past 1 on one corner,
// so the picture tiles there); a triangle without uv_vectors spans <0,0>, <1,0>, <1,1>; a rotated
// sphere wears a checker of its longitude and latitude (object uv_mapping), a box the six faces of its
// unfolded cross (a pigment uv_mapping item), with a uv-mapped normal on top; a torus the angles round
// its two circles.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.2, -6> look_at <0, 0.7, 0> }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, 0 pigment { color rgb <0.7, 0.7, 0.65> } }
mesh2 {
  vertex_vectors { 4, <-1, 0, 0>, <1, 0, 0>, <1, 2, 0>, <-1, 2, 0> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1.5, 1.2>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_mapping
  pigment { image_map { png "image_map_tiles.png" } }
  finish { ambient 0.3 }
  rotate y * -25 translate <-2.2, 0.1, 1>
}
mesh {
  triangle { <0, 0, 0>, <1.5, 0, 0>, <1.5, 1.5, 0> }
  uv_mapping
  pigment { checker color rgb <0.9, 0.2, 0.1> color rgb 1 scale 0.25 }
  translate <0.9, 0.1, 1.8>
}
sphere {
  <0, 0, 0>, 0.8
  uv_mapping
  pigment { checker color rgb <0.1, 0.3, 0.9> color rgb 0.95 scale <0.125, 0.25, 1> }
  rotate <30, 20, 0> translate <0.2, 0.8, -0.4>
}
box {
  <-0.6, 0, -0.6>, <0.6, 1.2, 0.6>
  texture {
    pigment { uv_mapping gradient x color_map { [0 color rgb <0.1, 0.7, 0.2>] [1 color rgb <1, 0.9, 0.2>] } frequency 4 }
    normal { uv_mapping gradient y 0.6 scale 0.1 }
  }
  rotate y * 35 translate <2.2, 0, 0.2>
}
torus {
  0.45, 0.18
  uv_mapping
  pigment { checker color rgb <0.9, 0.5, 0.1> color rgb 0.9 scale <0.0625, 0.25, 1> }
  rotate <-50, 0, 0> translate <-1.2, 0.45, -1.9>
}
