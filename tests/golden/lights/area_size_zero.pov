#version 3.7;
light_source { <0, 10, 0>, rgb 1 area_light x, z, 4, 0 }  // expect error: 2:54 area size
