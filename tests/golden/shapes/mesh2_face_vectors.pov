#version 3.7;
// face_indices given as vector expressions built on identifiers (shapes.inc writes F1+A, F2+A):
// a vector identifier after a face starts the next face, not a texture index.
#declare F1 = <0, 1, 2>;
#declare F2 = <1, 2, 3>;
#declare A = 0;
#declare M = mesh2 {
  vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <0, 1, 0>, <1, 1, 1> }
  face_indices { 2, F1 + A, F2 + A }
}
#debug concat(vstr(3, max_extent(M), ",", 0, 3), "\n")   // expect: 1.000,1.000,1.000
