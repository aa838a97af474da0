# Pictures: the in-memory image, reading and writing files, comparing two. Everything that needs
# OpenImageIO lives in a module loaded at run time (image_module.h), so that the executables do not
# load its ~260 shared libraries at start-up.
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

add_library(povtrace_image_oiio MODULE oiio_module.cpp encoding.cpp)
target_include_directories(povtrace_image_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_image_oiio PRIVATE glm::glm PkgConfig::OpenImageIO)
# povtrace_image_oiio.so beside build/povtrace, where the executable looks first.
set_target_properties(povtrace_image_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(povtrace_image STATIC encoding.cpp image_io.cpp compare.cpp palette.cpp png_indices.cpp)
target_include_directories(povtrace_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_image PUBLIC glm::glm Threads::Threads PRIVATE ZLIB::ZLIB ${CMAKE_DL_LIBS})
target_compile_definitions(povtrace_image PRIVATE POVTRACE_IMAGE_MODULE="$<TARGET_FILE:povtrace_image_oiio>")
add_dependencies(povtrace_image povtrace_image_oiio)
