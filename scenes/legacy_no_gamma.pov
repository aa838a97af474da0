// No #version and no assumed_gamma: POV-Ray 3.7 turns gamma handling off and writes colour values
// reference: --tolerance 0.0045 --max-fraction 0.0002
// to the file unchanged, as scenes from molecular viewers expect.
camera { location <0, 0, -5> look_at <0, 0, 0> }
light_source { <-10, 10, -10> color rgb <1, 1, 1> }
light_source { <10, -5, -10> color rgb <0.3, 0.3, 0.5> }
background { color rgb <0.1, 0.1, 0.2> }
sphere { <-1.2, 0, 0>, 1 pigment { color rgb <0.9, 0.5, 0.1> } }
sphere { <1.2, 0, 0>, 1 pigment { color red 0.2 green 0.6 blue 0.9 } finish { ambient 0.3 diffuse 0.4 } }
