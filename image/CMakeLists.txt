# Pictures: the in-memory image, reading and writing files (all through OpenImageIO), comparing two.
add_library(povtrace_image STATIC image_io.cpp compare.cpp)
target_include_directories(povtrace_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_image PUBLIC glm::glm PkgConfig::OpenImageIO)
