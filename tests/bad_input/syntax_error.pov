camera { location <0, 0, -3> look_at <0, 0, 0> }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> }
light_source { <0, 5, -5> color rgb 1 }
