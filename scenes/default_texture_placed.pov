#version 3.7;
// #default's texture goes to what gives none where the object is put in the scene, not where it was
// declared; a pigment of the object's own starts from the default as it stood where it was written.
global_settings { assumed_gamma 1 }
camera { location <0, 0, -6> look_at 0 }
light_source { <0, 5, -5> rgb 1 }
#default { texture { pigment { rgb <1, 0, 0> } finish { ambient 0.6 diffuse 0.2 } } }
#declare Ball = sphere { 0, 1 }
#declare Pair = union {
  sphere { <-2, 0, 0>, 0.5 }
  difference { box { <1.2, -0.5, -0.5>, <2.2, 0.5, 0.5> } sphere { <1.7, 0, -0.5>, 0.3 } }
}
#declare Marked = sphere { <0, 1.6, 0>, 0.4 pigment { rgb <0, 1, 0> } }
#default { texture { pigment { rgb <0, 0, 1> } finish { ambient 0.1 diffuse 0.8 specular 0.5 } } }
object { Ball }
object { Pair }
object { Marked }
