// bench: reflection and refraction: glass and mirror spheres over a checkered floor, with rays
// bouncing up to max_trace_level times and shadows filtered by the glass.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 5, -14> look_at <0, 1, 0> angle 55 }
light_source { <-10, 20, -20> color rgb 1 }
light_source { <15, 12, -5> color rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.1 } finish { reflection 0.1 } }
background { rgb <0.4, 0.5, 0.8> }

#declare I = 0;
#while (I < 36)
  #declare A = I * 10 * pi / 180 * 3.1;
  #declare P = <cos(A) * (2 + I / 6), 0.7, sin(A) * (2 + I / 6) + 3>;
  #if (mod(I, 2) = 0)
    sphere { P, 0.7 pigment { rgbf <0.95, 0.98, 1, 0.9> } finish { phong 0.9 phong_size 80 reflection 0.1 }
      interior { ior 1.5 } }
  #else
    sphere { P, 0.7 pigment { rgb 0.2 } finish { reflection 0.85 phong 0.5 } }
  #end
  #declare I = I + 1;
#end
