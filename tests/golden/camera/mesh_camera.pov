#version 3.7;
// mesh_camera { RAYS DISTRIBUTION [MAX_DISTANCE] MESH... [smooth] }: a declared mesh handed on
// through `mesh { Name }`, and mesh2 { Name } as well; smooth only with distribution 3.
#declare M = mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> uv_vectors <0, 0>, <1, 0>, <0, 1> } }
camera { mesh_camera { 1 0 mesh { M translate z } } location <0, 0, -0.1> }
camera { mesh_camera { 2 0 10 mesh { M } mesh2 { M } } location <0, 0, -0.1> }
camera { mesh_camera { 1 3 mesh { M } smooth } location <0, 0, -0.1> }
#debug "read\n"   // expect: read
camera { mesh_camera { 1 0 mesh { M } smooth } }   // expect error: 9:39 Smooth
