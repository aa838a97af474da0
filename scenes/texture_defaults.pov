// Where a surface's texture comes from: #default pigment and finish for objects that give none; a
// union's texture passed to the children without one (a child's own texture wins, and a child that
// gives only a finish gets the default pigment, not the union's); a texture { } block, a #declare'd
// texture amended by a finish, and a declared finish combined with a later pigment.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.9, 0.9, 1> }
#default { pigment { color rgb <0.85, 0.8, 0.6> } }
#default { finish { ambient 0.25 diffuse 0.65 } }
camera { location <0, 3.2, -7.5> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb <0.25, 0.25, 0.3> }
background { color rgb <0.5, 0.6, 0.75> }
plane { y, 0 }
#declare Teal = texture { pigment { color rgb <0.1, 0.6, 0.6> } finish { ambient 0.1 diffuse 0.8 } };
#declare Dull = finish { ambient 0.05 diffuse 0.5 };
sphere { <-2.6, 0.7, 1>, 0.7 }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> rotate <0, 30, 0> translate <-0.6, 0, 0.8> texture { Teal } }
union {
  sphere { <0, 0.35, 0>, 0.35 }
  cylinder { <0, 0, 0>, <0, 1.4, 0>, 0.1 texture { Teal } }
  sphere { <0, 1.4, 0>, 0.25 finish { Dull } }
  translate <1.4, 0, 0.6>
  pigment { color rgb <0.8, 0.3, 0.7> }
}
union {
  sphere { <-0.3, 0.4, 0>, 0.4 }
  sphere { < 0.3, 0.4, 0>, 0.4 }
  translate <3, 0, 1.4>
}
sphere { <-1.8, 0.35, -1.6>, 0.35 finish { Dull } pigment { color rgb <0.4, 0.8, 0.3> } }
sphere { < 0.2, 0.35, -1.8>, 0.35 texture { Teal finish { ambient 0.4 } } }
