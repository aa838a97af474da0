// A jittered area light (and a circular, oriented one) over spheres on a floor: POV-Ray's own picture
// of it changes from run to run, so it cannot be a reference scene; it is here to check that
// povtrace's jittered picture is the same for any thread count.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -8> look_at <0, 0.5, 0> angle 50 }
light_source { <-4, 8, -2> color rgb 0.7 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 adaptive 1 jitter }
light_source { <4, 6, -3> color rgb 0.5 area_light <2, 0, 0>, <0, 0, 2>, 4, 4 adaptive 0 jitter circular orient }
plane { y, 0 pigment { color rgb 0.9 } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb <0.8, 0.3, 0.2> } }
sphere { <1.4, 0.7, -0.5>, 0.7 pigment { color rgbf <0.3, 0.5, 1, 0.6> } }
box { <-0.4, 0, 1.2>, <0.6, 1.6, 2.2> pigment { color rgb <0.5, 0.8, 0.4> } }
