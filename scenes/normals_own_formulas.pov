// The normals POV-Ray bends by formulas of their own rather than by the pattern's slope: ripples,
// waves and quilted (two sets of controls), on tiles under a low light and a tight highlight so that
// every tilt shows; the last tile's ripples are rotated and scaled, to carry the normal through.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at <0, 0, 0> right x*6 up z*4 sky z }
light_source { <-6, 8, -3>, rgb 1 }
#macro Tile(Column, Row, Normal)
  box { <-0.95, -0.1, -0.95>, <0.95, 0, 0.95>
    texture { pigment { rgb <0.8, 0.75, 0.6> } normal { Normal } finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 40 } }
    translate <Column * 2 - 2, 0, 1 - Row * 2> }
#end
Tile(0, 0, normal { ripples 1.2 scale 0.15 })
Tile(1, 0, normal { waves 0.8 scale 0.15 })
Tile(2, 0, normal { ripples 0.9 frequency 2 phase 0.3 scale 0.3 })
Tile(0, 1, normal { quilted 0.8 scale 0.4 })
Tile(1, 1, normal { quilted 1.5 control0 0 control1 0.5 scale 0.3 })
Tile(2, 1, normal { ripples 1.5 scale <0.2, 0.2, 0.4> rotate y*30 translate 0.3 })
