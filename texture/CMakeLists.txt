# Looking textures up: the value of a pattern at a point, the colour of a pigment there. Between the
# scene model and the renderer (and the parser, which reports what cannot be looked up yet).
add_library(povtrace_texture STATIC
  cell_patterns.cpp
  default_maps.cpp
  discrete_patterns.cpp
  image_lookup.cpp
  noise_patterns.cpp
  pattern_random.cpp
  normal_perturbation.cpp
  pattern_value.cpp
  pigment_color.cpp
  shape_patterns.cpp
  warps.cpp
  wave_patterns.cpp
)
target_include_directories(povtrace_texture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_texture PUBLIC povtrace_scene)
