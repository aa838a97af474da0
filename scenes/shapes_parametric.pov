// Parametric surfaces: a sphere in longitude and latitude inside a sphere container, a torus
// tabulated with precompute and turned, and a rippled sheet whose box container cuts it (the cut
// shows no faces: a parametric has no inside).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -7.5> look_at <0, 0.8, 0> angle 45 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb <0.25, 0.25, 0.3> }
background { color rgb <0.5, 0.6, 0.75> }
plane { y, 0 pigment { color rgb <0.8, 0.78, 0.7> } }

parametric {
  function { 0.8 * cos(v) * cos(u) }
  function { 0.8 * sin(v) }
  function { 0.8 * cos(v) * sin(u) }
  <0, -pi / 2>, <2 * pi, pi / 2>
  contained_by { sphere { 0, 0.85 } }
  max_gradient 1.2
  accuracy 0.002
  translate <-2, 0.8, 0.4>
  pigment { color rgb <0.9, 0.3, 0.15> }
}

parametric {
  function { (0.6 + 0.25 * cos(v)) * cos(u) }
  function { 0.25 * sin(v) }
  function { (0.6 + 0.25 * cos(v)) * sin(u) }
  <0, 0>, <2 * pi, 2 * pi>
  contained_by { box { <-0.9, -0.3, -0.9>, <0.9, 0.3, 0.9> } }
  max_gradient 1
  accuracy 0.002
  precompute 12 x, y, z
  rotate <-60, 0, 0>
  translate <0, 0.9, 0>
  pigment { color rgb <0.2, 0.6, 0.8> }
  finish { specular 0.4 }
}

parametric {
  function { u }
  function { 0.15 * sin(4 * u) * cos(3 * v) }
  function { v }
  <-0.8, -0.8>, <0.8, 0.8>
  contained_by { box { <-0.6, -0.2, -0.8>, <0.8, 0.2, 0.8> } }
  max_gradient 1
  rotate <-30, 30, 0>
  translate <2, 0.8, 0.6>
  pigment { color rgb <0.5, 0.8, 0.3> }
}
