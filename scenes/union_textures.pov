// Unions: children moved by the union's transformations and wearing its texture unless they have
// their own; a declared union used twice through object { }.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.75 } }

#declare Snowman = union {
  sphere { <0, 0.5, 0>, 0.5 }
  sphere { <0, 1.2, 0>, 0.35 }
  sphere { <0, 1.2, -0.33>, 0.07 pigment { rgb <1, 0.4, 0> } }
  pigment { rgb <0.95, 0.95, 1> }
  finish { ambient 0.25 }
}
object { Snowman translate <-1.2, 0, 0> }
object { Snowman scale 0.8 rotate y*30 translate <1.2, 0, 0.5> pigment { rgb <0.6, 0.9, 0.6> } }
union {
  sphere { 0, 0.2 translate x }
  sphere { 0, 0.2 translate -x }
  rotate y*45
  translate <0, 0.2, -2>
}
