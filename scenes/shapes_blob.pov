// blob: spheres merging, a negative sphere carving a dent, cylinders with their rounded ends, a
// component stretched into an ellipsoid and the old `component` syntax, under a light with shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 3.5, -8>
  look_at  <0, 0.8, 0>
  right    x*image_width/image_height
  angle    50
}

light_source { <-5, 9, -7> color rgb 1 }
light_source { < 6, 4, -3> color rgb 0.3 }

background { color rgb <0.5, 0.65, 0.85> }

plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.6 } }

#declare Shiny = finish { phong 0.8 phong_size 60 }

// Three spheres, one of them negative.
blob {
  threshold 0.6
  sphere { <-0.5, 0, 0>, 1.0, 1 }
  sphere { < 0.5, 0, 0>, 1.0, 1 }
  sphere { < 0, 0.6, -0.4>, 0.6, -1 }
  translate <-2.4, 0.8, 0.5>
  pigment { rgb <0.85, 0.25, 0.2> }
  finish { Shiny }
}

// A cross of cylinders with a sphere at its hub, turned.
blob {
  threshold 0.5
  cylinder { <-1.2, 0, 0>, <1.2, 0, 0>, 0.5, 1 }
  cylinder { <0, 0, -1.2>, <0, 0, 1.2>, 0.5, 1 }
  cylinder { <0, -0.2, 0>, <0, 1.2, 0>, 0.4, 1 }
  sphere { <0, 0, 0>, 0.9, 1.5 }
  rotate <0, 30, 15>
  translate <0.2, 0.9, 0.6>
  pigment { rgb <0.3, 0.7, 0.35> }
  finish { Shiny }
}

// A stretched component beside a plain one, by the old syntax too, solved by Sturm sequences.
blob {
  threshold 0.5
  sphere { <0, 0, 0>, 0.7, 1 scale <1, 2, 1> }
  component 1, 0.8, <0.6, 0.3, 0>
  sturm
  scale 0.9
  translate <2.4, 0.9, 0.2>
  pigment { rgb <0.35, 0.45, 0.9> }
  finish { Shiny }
}
