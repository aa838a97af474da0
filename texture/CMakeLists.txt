# Looking textures up: the value of a pattern at a point, the colour of a pigment there. Between the
# scene model and the renderer (and the parser, which reports what cannot be looked up yet).
add_library(povtrace_texture STATIC
  default_maps.cpp
  image_lookup.cpp
  pattern_value.cpp
  pigment_color.cpp
)
target_include_directories(povtrace_texture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_texture PUBLIC povtrace_scene)
