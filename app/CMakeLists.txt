# The command line and INI files, kept apart from main() so that tests can drive them.
add_library(povtrace_options STATIC options.cpp)
target_include_directories(povtrace_options PUBLIC ${PROJECT_SOURCE_DIR})

# The default scene is compiled in, so that `povtrace` with no arguments works from any folder.
set(POVTRACE_DEFAULT_SCENE_FILE ${PROJECT_SOURCE_DIR}/scenes/showcase.pov)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${POVTRACE_DEFAULT_SCENE_FILE})
file(READ ${POVTRACE_DEFAULT_SCENE_FILE} POVTRACE_DEFAULT_SCENE_TEXT)
configure_file(default_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp @ONLY)

add_library(povtrace_app STATIC
  animation.cpp
  debug_stream.cpp
  render_job.cpp
  progress_line.cpp
  render_statistics.cpp
  render_command.cpp
  compare_command.cpp
  reference_renderer.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp
)
target_include_directories(povtrace_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_app PUBLIC povtrace_options povtrace_parser povtrace_render povtrace_image)
target_compile_definitions(povtrace_app PRIVATE POVTRACE_INCLUDE_DIR="${POVTRACE_INCLUDE_DIR}")

add_executable(povtrace main.cpp)
target_link_libraries(povtrace PRIVATE povtrace_app)
# The executable sits at build/povtrace, where the README and the scripts expect it.
set_target_properties(povtrace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
