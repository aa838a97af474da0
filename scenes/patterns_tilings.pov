// Tilings of POV-Ray 3.7 on six tiles: tiling 7, 17 and 26 (octagons and squares, hexagons with
// squares and triangles, Penrose kites and darts), and square, triangular and cubic with their
// default colours and a list of their own, lit from above.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right x*6 up z*4 sky z }
light_source { <3, 20, -5>, rgb 1 }
#declare Map = color_map { [0 rgb <0.1, 0.2, 0.5>] [0.5 rgb <0.9, 0.9, 0.8>] [1 rgb <0.6, 0.1, 0.1>] };
#macro Tile(Column, Row, Pigment)
  box { <-0.95, -0.1, -0.95>, <0.95, 0, 0.95>
    texture { pigment { Pigment } finish { ambient 0.3 diffuse 0.7 } }
    translate <Column * 2 - 2, 0, 1 - Row * 2> }
#end
Tile(0, 0, pigment { tiling 7 color_map { Map } scale 0.3 })
Tile(1, 0, pigment { tiling 17 color_map { Map } scale 0.25 })
Tile(2, 0, pigment { tiling 26 color_map { Map } scale 0.6 })
Tile(0, 1, pigment { square scale 0.4 })
Tile(1, 1, pigment { triangular rgb <0.9, 0.8, 0.2>, rgb <0.2, 0.3, 0.8> scale 0.4 })
Tile(2, 1, pigment { cubic rotate <20, 30, 0> })
