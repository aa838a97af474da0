#version 3.7;
// uv_mapping on bicubic patches: the uv_vectors spread over the patch's own grid, the grid's v
// running from the first corner to the second (POV-Ray's Compute_Texture_UV).
global_settings { assumed_gamma 1 }
camera { location <3, 6, -4> look_at <3, 0, 1.5> }
light_source { <0, 20, -10> rgb 1 }
#macro Patch(Shift, Pigment)
bicubic_patch { type 1 flatness 0.001 u_steps 4 v_steps 4
  uv_vectors <0, 0> <2, 0> <2, 1> <0, 1>
  <0, 0, 3> + Shift, <1, 0, 3> + Shift, <2, 0, 3> + Shift, <3, 0, 3> + Shift
  <0, 0, 2> + Shift, <1, 1, 2> + Shift, <2, 1, 2> + Shift, <3, 0, 2> + Shift
  <0, 0, 1> + Shift, <1, 0, 1> + Shift, <2, 0, 1> + Shift, <3, 0, 1> + Shift
  <0, 0, 0> + Shift, <1, 0, 0> + Shift, <2, 0, 0> + Shift, <3, 0, 0> + Shift
  uv_mapping
  texture { pigment { Pigment } finish { specular 0.4 } }
}
#end
Patch(<-1.7, 0, 0>, pigment { checker color rgb 1 color rgb <0, 0, 1> scale <0.25, 0.5, 1> })
Patch(<1.7, 0, 0>, pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <1, 1, 0>] } scale 2 })
