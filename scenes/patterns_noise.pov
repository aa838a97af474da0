// Patterns built on POV-Ray's noise and turbulence, side by side on six tiles: bozo, granite,
// marble and wood with turbulence, agate and wrinkles, each with its own colour map (wood and agate
// with POV-Ray's default ones), lit from above.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right x*6 up z*4 sky z }
light_source { <3, 20, -5>, rgb 1 }
#declare Gray = color_map { [0 rgb <0.1, 0.1, 0.3>] [0.5 rgb <0.9, 0.8, 0.6>] [1 rgb <0.3, 0.1, 0.1>] };
#macro Tile(Column, Row, Pigment)
  box { <-0.95, -0.1, -0.95>, <0.95, 0, 0.95>
    texture { pigment { Pigment } finish { ambient 0.3 diffuse 0.7 } }
    translate <Column * 2 - 2, 0, 1 - Row * 2> }
#end
Tile(0, 0, pigment { bozo color_map { Gray } scale 0.4 })
Tile(1, 0, pigment { granite color_map { Gray } })
Tile(2, 0, pigment { marble turbulence 0.8 octaves 4 color_map { Gray } scale 0.5 })
Tile(0, 1, pigment { wood turbulence <0.1, 0.2, 0> scale 0.3 rotate x*80 })
Tile(1, 1, pigment { agate agate_turb 0.6 scale 0.5 })
Tile(2, 1, pigment { wrinkles noise_generator 3 color_map { Gray } sine_wave })
