# The scene model: plain data shared by the parser (which fills it) and the renderer (which draws it).
add_library(povtrace_scene INTERFACE)
target_include_directories(povtrace_scene INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_scene INTERFACE glm::glm)
