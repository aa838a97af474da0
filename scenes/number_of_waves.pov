// global_settings { number_of_waves }: with three sources instead of ten, the ripples and waves
// patterns and their normals show far fewer crossing wave fronts.
#version 3.7;
global_settings { assumed_gamma 1.0 number_of_waves 3 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right x*6 up z*4 sky z }
light_source { <-6, 8, -3>, rgb 1 }
#macro Tile(Column, Row, Texture)
  box { <-0.95, -0.1, -0.95>, <0.95, 0, 0.95> texture { Texture } translate <Column * 2 - 2, 0, 1 - Row * 2> }
#end
#declare Shiny = finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 40 }
Tile(0, 0, texture { pigment { ripples color_map { [0 rgb 0.1] [1 rgb <1, 0.9, 0.7>] } scale 0.2 } })
Tile(1, 0, texture { pigment { waves color_map { [0 rgb 0.1] [1 rgb <0.7, 0.9, 1>] } scale 0.2 } })
Tile(2, 0, texture { pigment { ripples frequency 3 color_map { [0 rgb 0.1] [1 rgb 1] } scale 0.5 } })
Tile(0, 1, texture { pigment { rgb 0.8 } normal { ripples 1.2 scale 0.2 } finish { Shiny } })
Tile(1, 1, texture { pigment { rgb 0.8 } normal { waves 0.8 scale 0.2 } finish { Shiny } })
Tile(2, 1, texture { pigment { rgb 0.8 } normal { ripples 1 frequency 2 scale 0.3 } finish { Shiny } })
