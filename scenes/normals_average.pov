// normal { average normal_map { ... } }: the weighted mean of its entries' normals. Crossed gradient
// ridges (equal and 3:1 weights), and two sets of waves about different centres.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
light_source { <500, 500, -300>, rgb 0.75 }
light_source { <-500, 50, -300>, rgb 0.25 }
#declare Tile = box { <-1.8, -1.3, 0>, <1.8, 1.3, 0.1> pigment { rgb 1 } finish { phong 1 phong_size 100 } }
object { Tile normal { average normal_map {
  [gradient x, -5 scallop_wave scale 0.5] [gradient y, -5 scallop_wave scale 0.5] } } translate <-2, 1.5, 0> }
object { Tile normal { average normal_map {
  [3 gradient x, 5 triangle_wave scale 0.5] [1 gradient y, 5 triangle_wave scale 0.5] } } translate <2, 1.5, 0> }
object { Tile normal { average normal_map {
  [waves 2 frequency 3 translate <1, 1, 0>] [waves 2 frequency 3 translate <-1, -1, 0>] } } translate <-2, -1.5, 0> }
object { Tile normal { average normal_map {
  [1 quilted 0.8 scale 0.5] [2 ripples 0.6 scale 0.3] } } translate <2, -1.5, 0> }
