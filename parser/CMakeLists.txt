add_library(povtrace_parser STATIC
  token_stream.cpp
  symbols.cpp
  value.cpp
  builtins.cpp
  parser.cpp
  lights.cpp
  camera.cpp
  shapes.cpp
  height_grids.cpp
  object_modifiers.cpp
  directives.cpp
  expressions.cpp
  functions.cpp
  splines.cpp
  textures.cpp
  atmosphere.cpp
  radiosity_settings.cpp
  photon_settings.cpp
)
target_include_directories(povtrace_parser PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_parser PUBLIC povtrace_lexer povtrace_scene povtrace_geometry povtrace_texture povtrace_image)
