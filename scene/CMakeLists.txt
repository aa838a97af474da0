# The scene model: plain data shared by the parser (which fills it) and the renderer (which draws it).
add_library(povtrace_scene STATIC transform.cpp light.cpp shape.cpp function.cpp function_library.cpp noise.cpp hash_table.cpp spline.cpp texture_transform.cpp)
target_include_directories(povtrace_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_scene PUBLIC glm::glm)
