// photons: a glass sphere focuses a point light's photons into a bright spot on the floor within
// its (full) shadow, and a mirror cylinder throws a reflected caustic; both are photon targets.
// jitter 0, and two threads for both renderers: POV-Ray then shoots the same photons each time (its
// grid offsets come from per-thread random sequences; with +WT1 0.1% of its pixels move).
// reference: +WT2
#version 3.7;
global_settings {
    assumed_gamma 1
    max_trace_level 10
    photons { spacing 0.02 jitter 0 autostop 0 }
}
camera { location <0, 4, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <3, 8, -1> color rgb 1.2 }
background { color rgb <0.1, 0.1, 0.15> }
plane { y, 0 pigment { color rgb 0.8 } finish { ambient 0.05 diffuse 0.8 } }
sphere { <-0.8, 1, 0>, 0.8
    pigment { color rgbf <1, 1, 1, 0.95> }
    finish { ambient 0 diffuse 0 specular 0.6 roughness 0.005 }
    interior { ior 1.5 }
    photons { target refraction on reflection off collect off }
}
cylinder { <1.4, 0, 0.6>, <1.4, 1.4, 0.6>, 0.5
    pigment { color rgb <1, 0.85, 0.5> }
    finish { ambient 0 diffuse 0.1 reflection 0.8 }
    photons { target reflection on collect off }
}
