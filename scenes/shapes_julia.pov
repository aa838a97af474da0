// Julia fractals: quaternion sqr and cube, hypercomplex sqr and one sliced, moved and scaled.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -9> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, -0.6 pigment { checker color rgb 0.8 color rgb 0.5 } }
#declare Tex = texture { pigment { color rgb <1, 0.7, 0.3> } finish { phong 0.5 } }
julia_fractal { <-0.083, 0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 15
  texture { Tex } translate <-2.4, 0.8, 0> }
julia_fractal { <-0.03, 0.5, -0.2, -0.5> quaternion cube max_iteration 8 precision 15
  texture { Tex } rotate <0, 30, 0> translate <0, 0.8, 1> }
julia_fractal { <0.2, 0.1, 0.59, -0.2> hypercomplex sqr max_iteration 7 precision 15
  texture { pigment { color rgb <0.4, 0.7, 1> } } scale 0.8 translate <2.4, 0.8, 0> }
julia_fractal { <0.3, 0.2, 0.1, 0> hypercomplex sqr max_iteration 6 precision 10 slice <0, 0, 0.3, 1>, 0.1
  texture { Tex } scale 0.5 translate <-0.8, 0.1, -2.6> }
