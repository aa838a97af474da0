#version 3.7;
// checker takes its colours as a list, not through a color_map.
#declare P = pigment { checker color_map { [0 rgb 0] [1 rgb 1] } }  // expect error: 3:32 color_map
