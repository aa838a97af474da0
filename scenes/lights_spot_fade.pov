// Light sources: two spotlights (radius, falloff, tightness, point_at; one with POV-Ray's default
// cone and tightness 0), a point light whose light fades with distance (fade_distance, fade_power 2),
// a dim shadowless light that lights everything and casts no shadows, and coloured lights.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.5, 0> angle 55 }
background { color rgb 0.05 }
plane { y, 0 pigment { color rgb 0.8 } finish { ambient 0 } }
box { <-6, 0, 3>, <6, 4, 3.1> pigment { color rgb 0.8 } finish { ambient 0 } }
light_source { <-3, 6, -2> color rgb <1, 0.9, 0.6>
  spotlight radius 12 falloff 20 tightness 10 point_at <-2.5, 0, 0.5>
}
light_source { <3, 6, -1> color rgb <0.4, 0.7, 1>
  spotlight point_at <2.5, 0, 1.5>
}
light_source { <0, 0.6, -1.2> color rgb <1, 0.4, 0.3> fade_distance 0.8 fade_power 2 }
light_source { <0, 20, -20> color rgb 0.15 shadowless }
sphere { <-2.5, 0.7, 0.5>, 0.7 pigment { color rgb 0.9 } finish { ambient 0 } }
sphere { < 2.5, 0.7, 1.5>, 0.7 pigment { color rgb 0.9 } finish { ambient 0 } }
cylinder { <0, 0, 0.5>, <0, 1, 0.5>, 0.4 pigment { color rgb 0.9 } finish { ambient 0 } }
