#version 3.7;
// A patterned texture must say what its values look like.
#declare T = texture { gradient y scale 2 }  // expect error: 3:24 texture_map
