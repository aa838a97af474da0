// Focal blur: a row of spheres going away from the camera over a checkered floor, in focus at the
// third; nearer and further ones blur more the further they are from it. blur_samples 4, 19: the
// hexagonal grid of 19 in rounds of 7, 6 and 6, stopping early where the picture is flat enough.
#version 3.7;
global_settings { assumed_gamma 1 }
camera {
  location <0, 2.5, -7>
  look_at <0, 0.8, 0>
  angle 50
  aperture 0.6
  blur_samples 4, 19
  focal_point <0.5, 0.7, 0>
  confidence 0.95
  variance 1 / 2000
}
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.2 scale 0.8 } }
sphere { <-2.2, 0.7, -3>, 0.7 pigment { color rgb <0.9, 0.3, 0.2> } }
sphere { <-0.9, 0.7, -1.5>, 0.7 pigment { color rgb <0.9, 0.8, 0.2> } }
sphere { <0.5, 0.7, 0>, 0.7 pigment { color rgb <0.2, 0.8, 0.3> } finish { phong 0.6 } }
sphere { <1.9, 0.7, 2>, 0.7 pigment { color rgb <0.2, 0.4, 0.9> } }
sphere { <3.3, 0.7, 4.5>, 0.7 pigment { color rgb <0.7, 0.3, 0.8> } }
