cmake_minimum_required(VERSION 3.25)
project(povtrace VERSION 0.1.0 LANGUAGES CXX)

# Release by default: this is a renderer, and the reference tests render real images.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# x86-64-v3 (AVX2, FMA) is every x86 machine since 2015; POVTRACE_ARCH=native or x86-64 overrides it.
# -ffp-contract=off keeps floating point bit-identical to the order written in the source, so that the
# picture does not depend on which additions the compiler chose to fuse.
set(POVTRACE_ARCH "x86-64-v3" CACHE STRING "Value of -march")
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options(-march=${POVTRACE_ARCH})
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(glm REQUIRED)
# Debian 12's OpenImageIO CMake package names include folders of optional dependencies (OpenCV) that
# need not be installed, which makes CMake refuse it; its pkg-config file is sound.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(TBB REQUIRED)

# Where Debian installs POV-Ray's standard include library; POV-Ray's own Library_Path points there.
set(POVTRACE_INCLUDE_DIR "/usr/share/povray-3.7/include" CACHE PATH "POV-Ray standard include directory")

add_subdirectory(lexer)
add_subdirectory(scene)
add_subdirectory(geometry)
add_subdirectory(texture)
add_subdirectory(parser)
add_subdirectory(image)
add_subdirectory(render)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
