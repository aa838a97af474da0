// povtrace's default scene: what `povtrace` renders when given no scene file.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 2.2, -7>
  look_at  <0, 0.8, 0>
  right    x*image_width/image_height
  angle    50
}

light_source { <-6, 9, -7> color rgb <1, 0.96, 0.9> }
light_source { < 7, 5, -3> color rgb 0.35 }

background { color rgb <0.55, 0.7, 0.9> }

plane { y, 0 pigment { color rgb <0.75, 0.72, 0.66> } }

sphere { <0, 1.1, 0>, 1.1  pigment { color rgb <0.85, 0.18, 0.12> } finish { diffuse 0.7 } }
sphere { <-2.3, 0.6, 0.8>, 0.6 pigment { color rgb <0.15, 0.45, 0.85> } }
sphere { < 2.2, 0.75, 0.4>, 0.75 pigment { color rgb <0.2, 0.7, 0.3> } finish { ambient 0.2 diffuse 0.5 } }
sphere { < 0.9, 0.3, -1.8>, 0.3 pigment { color rgb <0.95, 0.8, 0.2> } }
sphere { <-1.0, 0.25, -2.2>, 0.25 pigment { color rgb 0.9 } }
