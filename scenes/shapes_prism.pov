// Swept outlines: prisms of each spline kind (a linear one with a hole), linear and conic sweeps,
// an open prism, and prisms in CSG for their insides.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 5, -9>
  look_at  <0, 0.6, 0.4>
  right    x*image_width/image_height
  angle    50
}

light_source { <-6, 9, -7> color rgb <1, 0.96, 0.9> }
light_source { < 7, 5, -4> color rgb 0.35 }

background { color rgb <0.55, 0.7, 0.9> }

plane { y, 0 pigment { checker color rgb <0.75, 0.72, 0.66> color rgb <0.6, 0.58, 0.52> } }

// Linear: a square with a square hole, two loops in one list.
prism {
  linear_sweep linear_spline 0, 0.6, 10,
  <-0.7, -0.7>, <0.7, -0.7>, <0.7, 0.7>, <-0.7, 0.7>, <-0.7, -0.7>,
  <-0.35, -0.35>, <0.35, -0.35>, <0.35, 0.35>, <-0.35, 0.35>, <-0.35, -0.35>
  rotate 20*y
  translate <-3.1, 0, 2.2>
  pigment { rgb <0.8, 0.35, 0.25> }
}

// Quadratic: a rounded blob, heights given upside down.
prism {
  quadratic_spline 0.9, 0, 6,
  <0.6, 0>, <0, -0.7>, <0.8, 0>, <0, 0.6>, <-0.7, 0>, <0, -0.7>
  translate <-1.1, 0, 2.4>
  pigment { rgb <0.3, 0.65, 0.35> }
}

// Cubic: a rounded four-pointed star (sturm): a guide point, the loop back to its first point,
// a guide point.
prism {
  cubic_spline 0, 0.5, 11,
  <0.25, -0.25>,
  <0.9, 0>, <0.25, 0.25>, <0, 0.9>, <-0.25, 0.25>, <-0.9, 0>, <-0.25, -0.25>, <0, -0.9>, <0.25, -0.25>,
  <0.9, 0>, <0.25, 0.25>
  sturm
  translate <0.9, 0, 2.4>
  pigment { rgb <0.35, 0.45, 0.85> }
}

// Bezier: a heart, two pieces.
prism {
  bezier_spline 0, 0.4, 8,
  <0, -0.8>, <0.5, -0.3>, <0.9, 0.3>, <0.4, 0.6>,
  <0.4, 0.6>, <0.15, 0.75>, <0, 0.5>, <0, -0.8>
  open
  scale 1.4
  translate <3.0, 0, 2.0>
  pigment { rgb <0.9, 0.75, 0.25> }
}

// Conic sweep, linear: a pyramid, apex down at the origin, turned over.
prism {
  conic_sweep linear_spline 0.4, 1, 5,
  <-0.7, -0.7>, <0.7, -0.7>, <0.7, 0.7>, <-0.7, 0.7>, <-0.7, -0.7>
  rotate 180*x
  translate <-2.6, 1, -1.2>
  pigment { rgb <0.75, 0.5, 0.8> }
}

// Conic sweep, cubic: a fluted cone.
prism {
  conic_sweep cubic_spline 0.2, 1.2, 7,
  <-0.5, 0.5>, <0.5, 0.5>, <0.6, -0.4>, <-0.3, -0.6>, <-0.5, 0.5>, <0.5, 0.5>, <0.6, -0.4>
  translate <-0.1, -0.2, -1.5>
  pigment { rgb <0.3, 0.8, 0.8> }
}

// Insides: a prism minus a smaller one, and a conic prism cut by a box.
difference {
  prism { linear_spline 0, 0.8, 4, <-0.6, -0.5>, <0.7, -0.4>, <0, 0.7>, <-0.6, -0.5> }
  prism { cubic_spline -0.1, 0.9, 7, <0, 0.3>, <0.3, 0>, <0, -0.3>, <-0.3, 0>, <0, 0.3>, <0.3, 0>, <0, -0.3> }
  rotate 15*y
  translate <2.4, 0, -1.3>
  pigment { rgb <0.85, 0.85, 0.8> }
}
intersection {
  prism { conic_sweep linear_spline -1, 0, 4, <-0.6, -0.6>, <0.6, -0.6>, <0, 0.6>, <-0.6, -0.6> }
  box { <-1, -0.7, -1>, <1, 0, 1> }
  translate <1.7, 0.7, 0.6>
  pigment { rgb <0.95, 0.55, 0.3> }
}
