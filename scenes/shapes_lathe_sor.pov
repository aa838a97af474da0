// Turned outlines: lathes of each spline kind (linear, quadratic, cubic, Bezier; one with sturm), a
// closed surface of revolution and an open one, and a lathe cut by a box to show its inside.
#version 3.7;
global_settings { assumed_gamma 1 }

camera {
  location <0, 5, -9>
  look_at  <0, 0.7, 0.4>
  right    x*image_width/image_height
  angle    50
}

light_source { <-6, 9, -7> color rgb <1, 0.96, 0.9> }
light_source { < 7, 5, -4> color rgb 0.35 }

background { color rgb <0.55, 0.7, 0.9> }

plane { y, 0 pigment { checker color rgb <0.75, 0.72, 0.66> color rgb <0.6, 0.58, 0.52> } }

// A linear lathe: a stepped pedestal, closed back to the axis.
lathe {
  linear_spline 8,
  <0, 0>, <0.8, 0>, <0.8, 0.25>, <0.45, 0.35>, <0.3, 1.1>, <0.55, 1.3>, <0.55, 1.45>, <0, 1.45>
  translate <-3.2, 0, 2.2>
  pigment { rgb <0.8, 0.35, 0.25> }
}

// A quadratic lathe, a ring-shaped bowl (sturm).
lathe {
  quadratic_spline 6,
  <0.2, -0.2>, <0.3, 0>, <0.8, 0.3>, <0.9, 0.9>, <0.6, 1.0>, <0.4, 0.9>
  sturm
  translate <-1.1, 0, 2.4>
  pigment { rgb <0.3, 0.65, 0.35> }
}

// A cubic lathe: a vase, its outline a closed loop.
lathe {
  cubic_spline 11,
  <0.05, 1.8>, <0, 0>, <0.6, 0.05>, <0.75, 0.6>, <0.3, 1.2>, <0.45, 1.8>, <0.38, 1.85>,
  <0.15, 1.2>, <0.5, 0.55>, <0, 0>, <0.6, 0.05>
  translate <0.9, 0, 2.3>
  pigment { rgb <0.35, 0.45, 0.85> }
}

// A Bezier lathe: a spinning top.
lathe {
  bezier_spline 8,
  <0, 0>, <0.3, 0.05>, <1.0, 0.45>, <0.7, 0.9>,
  <0.7, 0.9>, <0.5, 1.1>, <0.1, 1.1>, <0, 1.6>
  translate <3.0, 0, 2.0>
  pigment { rgb <0.9, 0.75, 0.25> }
}

// A closed surface of revolution: a goblet.
sor {
  8,
  <0, -0.1>, <0.55, 0>, <0.12, 0.25>, <0.1, 0.8>, <0.45, 1.1>, <0.6, 1.6>, <0.55, 1.7>, <0.5, 1.8>
  translate <-2.6, 0, -1.2>
  pigment { rgb <0.75, 0.5, 0.8> }
}

// An open one, tilted, so that its inside shows.
sor {
  6,
  <0.3, -0.2>, <0.35, 0>, <0.55, 0.5>, <0.4, 0.9>, <0.6, 1.2>, <0.7, 1.4>
  open
  rotate <-35, 0, 20>
  translate <-0.1, 0.55, -1.5>
  pigment { rgb <0.3, 0.8, 0.8> }
}

// A lathe's inside, by a difference with a box.
difference {
  lathe {
    cubic_spline 6,
    <0, -0.3>, <0, 0>, <0.7, 0.2>, <0.6, 0.9>, <0, 1.2>, <0, 1.5>
  }
  box { <0, -1, -1>, <1, 2, 0> }
  rotate 30*y
  translate <2.4, 0, -1.3>
  pigment { rgb <0.85, 0.85, 0.8> }
}
