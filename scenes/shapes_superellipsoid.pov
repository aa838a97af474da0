// Superellipsoids from rounded box to star, one moved and scaled, in a CSG and casting shadows.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3.5, -9> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.5 } }
#declare Tex = texture { pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.6 } }
superellipsoid { <0.2, 0.2> texture { Tex } translate <-2.4, 1, 0> }
superellipsoid { <1, 0.3> texture { Tex } rotate <30, 40, 0> translate <0, 1.1, 0> }
superellipsoid { <2.5, 2.5> texture { Tex } scale <1, 1.2, 1> translate <2.4, 1.2, 0> }
difference {
  superellipsoid { <0.5, 0.5> }
  sphere { <0, 0, -1>, 0.7 }
  texture { pigment { color rgb <0.3, 0.7, 1> } finish { specular 0.4 } }
  scale 0.7 translate <-1, 0.7, -2.2>
}
superellipsoid { <0.6, 1.6> texture { Tex } scale 0.6 translate <1.3, 0.6, -2.4> }
