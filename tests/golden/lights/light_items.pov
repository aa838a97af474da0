#version 3.7;
// Every light_source item parses, in any order, with transformations between them.
#declare Lamp = light_source { <1, 2, 3>, rgb <1, 0.5, 0.25>
  spotlight radius 20 falloff 30 tightness 5 point_at <0, 0, 0>
  translate y
  fade_distance 10 fade_power 2
  area_light <1, 0, 0>, <0, 0, 1>, 3, 3 adaptive 1 jitter circular orient area_illumination on
  media_interaction off media_attenuation on
  photons { refraction on reflection off area_light }
  looks_like { sphere { 0, 0.1 pigment { rgb 1 } } }
  rotate 10*y
}
light_source { Lamp translate x }
light_source { <0, 5, 0>, rgb 1 cylinder radius 1 falloff 2 point_at <0, 0, 0> }
light_source { <0, 5, 0>, rgb 1 parallel point_at <0, 0, 0> shadowless }
object { Lamp scale 2 }
#debug "parsed\n"  // expect: parsed
