#version 3.7;
// Only plain textures layer: nothing goes over a patterned texture.
#declare T = texture { bozo texture_map { [0 pigment { rgb 1 }] [1 pigment { rgb 0 }] } }
  texture { pigment { rgbt 0.5 } }  // expect error: 4:3 layer
