// Cell, wave and shape patterns on six tiles: crackle (with form and metric), cells, ripples and
// waves from POV-Ray's fixed wave sources, and leopard and a three-armed spiral, lit from above.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right x*6 up z*4 sky z }
light_source { <3, 20, -5>, rgb 1 }
#declare Map = color_map { [0 rgb <0.2, 0.1, 0.1>] [0.3 rgb <0.8, 0.6, 0.2>] [1 rgb <0.2, 0.5, 0.9>] };
#macro Tile(Column, Row, Pigment)
  box { <-0.95, -0.1, -0.95>, <0.95, 0, 0.95>
    texture { pigment { Pigment } finish { ambient 0.3 diffuse 0.7 } }
    translate <Column * 2 - 2, 0, 1 - Row * 2> }
#end
Tile(0, 0, pigment { crackle color_map { Map } scale 0.4 })
Tile(1, 0, pigment { crackle metric 1 form <1, 0, 0> offset 0.1 color_map { Map } scale 0.5 })
Tile(2, 0, pigment { cells color_map { Map } scale 0.3 })
Tile(0, 1, pigment { ripples frequency 4 color_map { Map } })
Tile(1, 1, pigment { waves frequency 2 phase 0.2 color_map { Map } })
Tile(2, 1, pigment { spiral1 3 color_map { Map } rotate x*90 scale 0.5 })
