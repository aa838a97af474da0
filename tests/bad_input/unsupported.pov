camera { location <0, 0, -3> look_at <0, 0, 0> }
#declare Ball = sphere { <0, 0, 0>, 1 pigment { color rgb 1 } }
#declare Hit = pattern { checker };
