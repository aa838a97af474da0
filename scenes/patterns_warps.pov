// Warps of POV-Ray 3.7 on six tiles: repeat with flip and offset, a black hole (and repeated ones
// moved at random), turbulence as a warp between transformations, and the cylindrical and toroidal
// mappings, each over a checker or a gradient.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right x*6 up z*4 sky z }
light_source { <3, 20, -5>, rgb 1 }
#declare Ramp = color_map { [0 rgb <0.9, 0.9, 0.2>] [0.5 rgb <0.1, 0.4, 0.2>] [1 rgb <0.9, 0.9, 0.2>] };
#macro Tile(Column, Row, Pigment)
  box { <-0.95, -0.1, -0.95>, <0.95, 0, 0.95>
    texture { pigment { Pigment } finish { ambient 0.3 diffuse 0.7 } }
    translate <Column * 2 - 2, 0, 1 - Row * 2> }
#end
Tile(0, 0, pigment { gradient x color_map { Ramp } warp { repeat x * 0.6 flip x offset z * 0.25 } rotate y * 30 })
Tile(1, 0, pigment { checker rgb 1, rgb <0.8, 0.1, 0.1> scale 0.25 warp { black_hole <0, 0, 0>, 0.7 strength 1.5 falloff 3 } })
Tile(2, 0, pigment { checker rgb 1, rgb <0.1, 0.1, 0.8> scale 0.2 warp { black_hole <0, 0, 0>, 0.3 repeat <0.8, 0, 0.8> turbulence <0.2, 0, 0.2> } })
Tile(0, 1, pigment { gradient z color_map { Ramp } warp { turbulence 0.4 octaves 3 } scale 0.5 warp { turbulence 0.2 } translate x })
Tile(1, 1, pigment { checker rgb 1, rgb 0.2 scale 0.1 warp { cylindrical orientation y dist_exp 1 } })
Tile(2, 1, pigment { checker rgb 1, rgb <0.2, 0.6, 0.2> scale 0.1 warp { toroidal major_radius 0.5 orientation y } })
