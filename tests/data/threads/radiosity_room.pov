#version 3.7;
// Radiosity between surfaces that see each other: POV-Ray's own picture changes from run to run
// (its threads fill the sample cache in whatever order they finish), so this scene only checks that
// povtrace's does not depend on the thread count.
global_settings {
  assumed_gamma 1
  radiosity { pretrace_start 0.08 pretrace_end 0.02 count 30 error_bound 0.5 recursion_limit 2 }
}
camera { location <0, 2, -5> look_at <0, 0.8, 0> }
light_source { <2, 4, -3> color rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.9, 0.3, 0.2> } }
box { <-2.5, 0, 1>, <2.5, 3, 1.2> pigment { rgb <0.3, 0.5, 0.9> } }
sphere { <-0.8, 0.7, 0>, 0.7 pigment { rgb 1 } finish { specular 0.4 } }
sphere { <0.9, 0.5, -0.3>, 0.5 pigment { rgb <0.9, 0.8, 0.2> } finish { reflection 0.2 } }
