// interior { dispersion }: a glass prism and a glass sphere in front of a black and white stripe
// wall; the light through them splits into bands of hue (7, and 12 for the sphere) that each bend
// by their own index, so the stripes' edges show coloured fringes.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 10 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
plane { z, 3 pigment { gradient x color_map { [0.5 color rgb 1] [0.5 color rgb 0.05] } scale 0.5 }
    finish { ambient 0.6 diffuse 0.4 } }
plane { y, 0 pigment { color rgb 0.6 } }
prism { linear_spline -1, 1, 4, <-0.8, -0.6>, <0.8, -0.6>, <0, 0.8>, <-0.8, -0.6>
    rotate -90*x rotate 20*y translate <-1.3, 1.2, 0>
    pigment { color rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 }
    interior { ior 1.5 dispersion 1.15 }
}
sphere { <1.3, 1.1, 0>, 0.9
    pigment { color rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 }
    interior { ior 1.4 dispersion 1.1 dispersion_samples 12 }
}
