// camera { normal { ... } }: the rays bent as surface normals would be, the pattern looked up at each
// ray's screen position (from -0.5 to 0.5): quilted squares, shown over a checkered floor and wall.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> right x*4/3 angle 50 normal { quilted 0.15 scale 0.125 } }
light_source { <-4, 8, -6>, rgb 1 }
plane { y, 0 pigment { checker rgb <0.9, 0.85, 0.7>, rgb <0.2, 0.3, 0.5> } }
plane { z, 4 pigment { checker rgb 1, rgb <0.6, 0.2, 0.1> scale 0.5 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.3, 0.7, 0.4> } finish { phong 0.6 } }
