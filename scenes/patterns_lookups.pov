// Patterns that look something else up, on six tiles: a user function, pigment_pattern, an object,
// average, a df3 density file (POV-Ray's spiral.df3) and a mandel fractal with its default map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right x*6 up z*4 sky z }
light_source { <3, 20, -5>, rgb 1 }
#declare Map = color_map { [0 rgb <0.1, 0.3, 0.2>] [0.5 rgb <0.9, 0.8, 0.3>] [1 rgb <0.5, 0.1, 0.6>] };
#macro Tile(Column, Row, Pigment)
  box { <-0.95, -0.1, -0.95>, <0.95, 0, 0.95>
    texture { pigment { Pigment } finish { ambient 0.3 diffuse 0.7 } }
    translate <Column * 2 - 2, 0, 1 - Row * 2> }
#end
Tile(0, 0, pigment { function { sin(x * 6) * cos(z * 4) * 0.5 + 0.5 } color_map { Map } })
Tile(1, 0, pigment { pigment_pattern { checker rgb <1, 0, 0>, rgb <0, 0, 1> scale 0.3 } color_map { Map } })
Tile(2, 0, pigment { object { torus { 0.6, 0.2 } rgb <0.2, 0.2, 0.3>, rgb <0.9, 0.6, 0.2> } })
Tile(0, 1, pigment { average pigment_map { [1 gradient x color_map { Map }] [2 bozo scale 0.2] } })
Tile(1, 1, pigment { density_file df3 "spiral.df3" interpolate 1 color_map { Map }
                     translate <-0.5, -0.5, -0.5> rotate x * 90 scale <1.8, 0.1, 1.8> })
Tile(2, 1, pigment { mandel 30 scale 0.6 rotate x * 90 translate x * 0.7 })
