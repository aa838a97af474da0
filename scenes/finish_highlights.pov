// Highlights: phong with the default and an explicit phong_size, specular with the default and an
// explicit roughness, metallic (highlights take the surface's colour) with phong and with specular,
// under a white and an orange light, so that each highlight shows its light's colour.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -8> look_at <0, 1.5, 0> }
light_source { <-6, 9, -8> color rgb 1 }
light_source { < 8, 4, -5> color rgb <1, 0.6, 0.2> }
background { color rgb <0.1, 0.1, 0.15> }
plane { y, 0 pigment { color rgb <0.5, 0.55, 0.6> } finish { phong 0.4 phong_size 10 } }
#declare Blue = pigment { color rgb <0.2, 0.35, 0.8> };
#declare Gold = pigment { color rgb <0.85, 0.6, 0.15> };
sphere { <-3.2, 2.7, 2.5>, 0.8 pigment { Blue } finish { phong 1 } }
sphere { <-1.1, 2.7, 2.5>, 0.8 pigment { Blue } finish { phong 0.7 phong_size 200 } }
sphere { < 1.1, 2.7, 2.5>, 0.8 pigment { Blue } finish { specular 0.8 } }
sphere { < 3.2, 2.7, 2.5>, 0.8 pigment { Blue } finish { specular 1 roughness 0.002 } }
sphere { <-2.2, 0.8, 0>, 0.8 pigment { Gold } finish { phong 1 phong_size 30 metallic } }
sphere { < 0,   0.8, 0>, 0.8 pigment { Gold } finish { specular 0.9 roughness 0.01 metallic 0.5 } }
sphere { < 2.2, 0.8, 0>, 0.8 pigment { Gold } finish { diffuse 0.4 phong 0.5 specular 0.5 roughness 0.1 } }
