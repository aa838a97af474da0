// interior { caustics }: a bumpy clear slab over a floor and a clear sphere beside it; the light
// that crosses their surfaces head-on is brightened (POV-Ray's faked caustics), so the floor shows
// bright patches under them. Both are hollow with ior 1, so eye rays pass straight through.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -7> look_at <0, 0.5, 0> angle 55 }
light_source { <1, 12, -2> color rgb 1 }
background { color rgb <0.2, 0.25, 0.3> }
plane { y, 0 pigment { checker color rgb 0.7 color rgb 0.5 } finish { ambient 0.1 diffuse 0.7 } }
box { <-3.5, 2.4, -1.5>, <0.5, 2.5, 2.5>
    hollow
    pigment { color rgbf <0.8, 0.9, 1, 0.9> }
    normal { bumps 0.6 scale 0.4 }
    interior { caustics 1 }
}
sphere { <2, 1, 0>, 1
    hollow
    pigment { color rgbf <1, 0.9, 0.7, 0.85> }
    interior { caustics 0.5 }
}
