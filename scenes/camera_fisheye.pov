// A fisheye camera: a 200 degree circle of view, black (transparent) beyond it, over a checkered
// room of spheres. The curved projections are also covered by the conformance corpus (camera/*).
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  fisheye
  location <0, 1.5, -3>
  look_at <0, 1, 0>
  angle 200
}

light_source { <3, 6, -4> color rgb 1 }
light_source { <-4, 3, -2> color rgb 0.4 shadowless }

plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.8> color rgb <0.2, 0.3, 0.5> } }
plane { z, 4 pigment { checker color rgb 0.7 color rgb 0.3 scale 0.5 } }
#declare I = 0;
#while (I < 7)
  sphere {
    <3 * cos(I * pi / 3.5), 0.5 + 0.2 * I, 2 + 3 * sin(I * pi / 3.5)>, 0.5
    pigment { color rgb <mod(I, 2), mod(I, 3) / 2, 1 - I / 7> }
    finish { phong 0.8 reflection 0.1 }
  }
  #declare I = I + 1;
#end
