# Looking textures up: the value of a pattern at a point, the colour of a pigment there. Between the
# scene model and the renderer (and the parser, which reports what cannot be looked up yet).
add_library(povtrace_texture STATIC
  cell_patterns.cpp
  crackle_neighbourhood.cpp
  default_maps.cpp
  discrete_patterns.cpp
  fractal_patterns.cpp
  image_lookup.cpp
  lookup_patterns.cpp
  noise_patterns.cpp
  normal_perturbation.cpp
  pattern_bumps.cpp
  pattern_random.cpp
  pattern_value.cpp
  penrose_tiling.cpp
  pigment_color.cpp
  shape_patterns.cpp
  surface_patterns.cpp
  surface_point.cpp
  texture_functions.cpp
  tiling_pattern.cpp
  warps.cpp
  wave_sources.cpp
  wave_patterns.cpp
)
target_include_directories(povtrace_texture PUBLIC ${PROJECT_SOURCE_DIR})
# The object pattern asks geometry whether a point is inside its object.
target_link_libraries(povtrace_texture PUBLIC povtrace_scene povtrace_geometry)
