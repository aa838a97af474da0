// Smooth triangles whose corner normals are of different lengths: POV-Ray blends them as unit
// vectors (a mesh2 octahedron-like cap with <-1,-1,-1> beside -x, a mesh and a lone smooth_triangle);
// a lone smooth_triangle whose corner normals disagree about its side is degenerate.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0, 0> }
light_source { <-4, 6, -8> color rgb 1 }
#declare Shiny = finish { ambient 0.1 diffuse 0.7 specular 0.6 roughness 0.02 }
mesh2 {
  vertex_vectors { 5, <-1, -1, -1>, <1, -1, -1>, <-1, 1, -1>, <1, 1, -1>, <0, 0, -1.8> }
  normal_vectors { 5, <-1, -1, -1>, <3, -3, -3>, <-0.2, 0.2, -0.2>, <1, 1, -1>, <0, 0, -4> }
  face_indices { 4, <4, 0, 1>, <4, 1, 3>, <4, 3, 2>, <4, 2, 0> }
  normal_indices { 4, <4, 0, 1>, <4, 1, 3>, <4, 3, 2>, <4, 2, 0> }
  pigment { rgb <1, 0.7, 0.4> }
  finish { Shiny }
  translate -1.6 * x
}
mesh {
  smooth_triangle { <-1, -1, 0>, <-5, 0, -1>, <1, -1, 0>, <0.2, 0, -0.2>, <0, 1, 0>, <0, 3, -3> }
  pigment { rgb <0.5, 0.8, 1> }
  finish { Shiny }
  translate 1.4 * x
}
smooth_triangle { <-1, -2, 0>, <-0.5, 2, -3>, <1, -2, 0>, <0.1, 0.2, -0.3>, <0, -1, -1>, <0, 1, -5>
  pigment { rgb <0.7, 1, 0.6> }
  finish { Shiny }
  translate <0, 0.4, -0.5>
}
plane { y, -2.2 pigment { rgb 0.6 } }
// Degenerate: its corner normals lie on both sides of its face, so POV-Ray never hits it.
smooth_triangle { <1.5, -2, -1>, <0, -4, -1>, <3, -2, -1>, <1, 1, -1>, <2, -1, -2>, <-0.1, 0, -0.1>
  pigment { rgb <1, 0.3, 0.3> }
}
