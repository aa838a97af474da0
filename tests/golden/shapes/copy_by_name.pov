#version 3.7;
// Any shape or CSG keyword followed by a declared object's name copies that object, whatever its
// kind (the mesh_camera scenes write `mesh { Mesh placement }`); a CSG's child may be a bare name.
#macro E(Name, O)
  #debug concat(Name, " ", vstr(3, min_extent(O), ",", 0, 4), " ", vstr(3, max_extent(O), ",", 0, 4), "\n")
#end
#declare B = box { 0, 1 }
E("sphere", sphere { B translate x })   // expect: sphere 1.0000,0.0000,0.0000 2.0000,1.0000,1.0000
E("mesh", mesh { B scale 2 })   // expect: mesh 0.0000,0.0000,0.0000 2.0000,2.0000,2.0000
#declare M = mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } }
E("mesh2", mesh2 { M translate z })   // expect: mesh2 0.0000,0.0000,1.0000 1.0000,1.0000,1.0000
E("union", union { B translate -x })   // expect: union -1.0000,0.0000,0.0000 0.0000,1.0000,1.0000
E("child", union { sphere { 0, 0.5 } B translate y })   // expect: child -0.5000,0.5000,-0.5000 1.0000,2.0000,1.0000
#declare A = array[2] { B, sphere { 0, 3 } }
E("element", cylinder { A[1] scale 0.5 })   // expect: element -1.5000,-1.5000,-1.5000 1.5000,1.5000,1.5000
