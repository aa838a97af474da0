// bench: CSG several levels deep: a grid of pierced, rounded blocks (differences of intersections
// and unions), every one tested as a whole and then child by child.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 14, -18> look_at <0, 0, 0> angle 55 }
light_source { <-20, 40, -30> color rgb 1 }
light_source { <25, 20, -5> color rgb 0.3 }
plane { y, -1 pigment { checker rgb 0.8, rgb 0.3 scale 2 } }

#declare Block = difference {
  intersection {
    box { -1, 1 }
    sphere { 0, 1.35 }
    merge { cylinder { -2 * x, 2 * x, 0.95 } cylinder { -2 * z, 2 * z, 0.95 } cylinder { -2 * y, 2 * y, 0.95 } }
  }
  union {
    cylinder { -2 * x, 2 * x, 0.45 }
    cylinder { -2 * y, 2 * y, 0.45 }
    cylinder { -2 * z, 2 * z, 0.45 }
    difference { sphere { 0, 0.8 } box { -0.3, 0.3 } }
  }
  union {
    #declare K = 0;
    #while (K < 8)
      sphere { <1, 1, 1> * 0.9, 0.3 rotate y * 90 * K rotate x * (K > 3 ? 90 : 0) }
      #declare K = K + 1;
    #end
  }
}

#declare I = -6;
#while (I <= 6)
  #declare J = -4;
  #while (J <= 6)
    object { Block
      rotate <I * 17, J * 29, 0>
      translate <I * 2.6, 0, J * 2.6>
      pigment { rgb <0.5 + I / 14, 0.6, 0.5 - J / 14> }
      finish { phong 0.4 } }
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
