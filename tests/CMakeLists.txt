include(GoogleTest)

# Unit tests: one executable, one file per module under test.
add_executable(povtrace_unit_tests
  lexer_test.cpp
  decimal_fast_path_test.cpp
  crackle_neighbourhood_test.cpp
  csg_nearest_test.cpp
  csg_child_boxes_test.cpp
  token_recording_test.cpp
  iridescence_test.cpp
  fake_caustics_test.cpp
  dispersion_test.cpp
  photon_map_test.cpp
  photon_settings_test.cpp
  media_test.cpp
  radiosity_test.cpp
  diagnostic_test.cpp
  options_test.cpp
  builtins_test.cpp
  animation_test.cpp
  debug_stream_test.cpp
  function_test.cpp
  geometry_test.cpp
  kd_tree_test.cpp
  height_field_test.cpp
  height_grid_test.cpp
  finish_terms_test.cpp
  pattern_test.cpp
  pattern_sharing_test.cpp
  normal_perturbation_test.cpp
  bump_map_test.cpp
  png_indices_test.cpp
  smooth_triangle_normals_test.cpp
  wave_sources_test.cpp
  pattern_bumps_test.cpp
  average_normal_test.cpp
  camera_normal_test.cpp
  texture_average_test.cpp
  hit_order_test.cpp
  default_texture_test.cpp
  bicubic_patch_uv_test.cpp
  legacy_image_gamma_test.cpp
  surface_uv_test.cpp
  atmosphere_test.cpp
  camera_rays_test.cpp
  lathe_test.cpp
  prism_test.cpp
  image_lookup_test.cpp
  text_test.cpp
  polynomial_surface_test.cpp
  blob_surface_test.cpp
  superellipsoid_test.cpp
  bicubic_patch_test.cpp
  ovus_test.cpp
  sphere_sweep_test.cpp
  julia_fractal_test.cpp
  isosurface_test.cpp
  parametric_test.cpp
  area_light_jitter_test.cpp
  projected_light_test.cpp
  focal_blur_test.cpp
)
target_link_libraries(povtrace_unit_tests PRIVATE povtrace_lexer povtrace_parser povtrace_geometry povtrace_render povtrace_texture povtrace_options
  povtrace_app GTest::gtest_main)
target_compile_definitions(povtrace_unit_tests PRIVATE
  POVTRACE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(povtrace_unit_tests DISCOVERY_TIMEOUT 30)

# ---------------------------------------------------------------------------------------------------
# Bad input: each case runs povtrace and expects a clean failure with a message matching a pattern.
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad_input)
function(add_bad_input_test name expect)
  add_test(NAME bad_input.${name}
    COMMAND ${CMAKE_COMMAND} -DPOVTRACE=$<TARGET_FILE:povtrace>
      -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/bad_input/${name} "-DARGS=${ARGN}" "-DEXPECT=${expect}"
      -DOUTPUT=out.png -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expecting_error.cmake)
endfunction()

#                  name                  stderr must match                                        arguments
add_bad_input_test(missing_scene         "cannot open scene file .*no_such_scene.pov"               +I${BAD}/no_such_scene.pov +Oout.png)
add_bad_input_test(unterminated_string   "unterminated_string.pov:2:17: error: unterminated string" +I${BAD}/unterminated_string.pov +Oout.png)
add_bad_input_test(unterminated_comment  "unterminated_comment.pov:2:1: error: unterminated comment" +I${BAD}/unterminated_comment.pov +Oout.png)
add_bad_input_test(stray_character       "stray_character.pov:2:23: error: unexpected character '@'" +I${BAD}/stray_character.pov +Oout.png)
add_bad_input_test(missing_include       "missing_include.pov:1:10: error: cannot find include file 'no_such_file_anywhere.inc'" +I${BAD}/missing_include.pov +Oout.png)
add_bad_input_test(unreadable_include    "unreadable_include.pov:1:10: error: cannot read include file" +I${BAD}/unreadable_include.pov +Oout.png)
add_bad_input_test(error_in_include      "has_error.inc:3:55: error: .*included from .*include_with_error.pov:1:10" +I${BAD}/include_with_error.pov +Oout.png)
add_bad_input_test(syntax_error          "syntax_error.pov:3:1: error: expected .*'}'.*light_source" +I${BAD}/syntax_error.pov +Oout.png)
add_bad_input_test(undeclared_identifier "undeclared.pov:1:21: error: undeclared identifier 'Radius'" +I${BAD}/undeclared.pov +Oout.png)
add_bad_input_test(unsupported_feature   "unsupported.pov:3:16: error: 'pattern' is not supported yet" +I${BAD}/unsupported.pov +Oout.png)
add_bad_input_test(bad_switch_value      "error: .*\\+Wabc"                                        +I${BAD}/syntax_error.pov +Wabc +Oout.png)
add_bad_input_test(missing_ini           "error: .*no_such_settings.ini"                          ${BAD}/no_such_settings.ini +I${BAD}/syntax_error.pov +Oout.png)
add_bad_input_test(unknown_output_format "error: .*\\+FZ"                                          +I${BAD}/syntax_error.pov +FZ +Oout.png)
add_bad_input_test(bad_font              "bad_font.pov:2:12: error: cannot read TrueType font .*not_a_font.ttf" +I${BAD}/bad_font.pov +Oout.png)

# ---------------------------------------------------------------------------------------------------
# Reference tests: every scene under scenes/, rendered by POV-Ray during the test run and by povtrace
# at the same switches, compared by `povtrace compare` (at most 0.5% of pixels off by more than 0.02).
# A scene may ask for stricter criteria with a line `// reference: --max-fraction 0.001`, or for more
# switches for both renderers (`// reference: +L/some/folder`); a folder's reference.txt adds lines
# to each scene in it.
# scenes/expected_failures.txt lists "scene variant reason" for known mismatches; such a test fails
# when the scene starts to match, so that the list stays honest.
set(POVTRACE_REFERENCE_VARIANTS "noaa;aa")
set(POVTRACE_REFERENCE_SWITCHES_noaa "+W320;+H240;-A")
set(POVTRACE_REFERENCE_SWITCHES_aa "+W320;+H240;+A0.3")

file(GLOB_RECURSE reference_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.pov)
set(expected_failures_file ${PROJECT_SOURCE_DIR}/scenes/expected_failures.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${expected_failures_file})
file(STRINGS ${expected_failures_file} expected_failures REGEX "^[^#]")

foreach(scene ${reference_scenes})
  file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR}/scenes ${scene})
  string(REGEX REPLACE "\\.pov$" "" name ${relative})
  string(REPLACE "/" "." test_name ${name})
  file(STRINGS ${scene} criteria_lines REGEX "^// reference: ")
  # Scenes written by other programs are kept as written: their folder's reference.txt holds the lines.
  get_filename_component(scene_folder ${scene} DIRECTORY)
  if(EXISTS ${scene_folder}/reference.txt)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${scene_folder}/reference.txt)
    file(STRINGS ${scene_folder}/reference.txt folder_lines REGEX "^// reference: ")
    list(APPEND criteria_lines ${folder_lines})
  endif()
  set(criteria "")
  foreach(line ${criteria_lines})
    string(REGEX REPLACE "^// reference: " "" line ${line})
    separate_arguments(line_arguments UNIX_COMMAND "${line}")
    list(APPEND criteria ${line_arguments})
  endforeach()
  foreach(variant ${POVTRACE_REFERENCE_VARIANTS})
    set(test reference.${test_name}.${variant})
    add_test(NAME ${test}
      COMMAND povtrace compare ${scene} ${POVTRACE_REFERENCE_SWITCHES_${variant}} ${criteria}
        --reference-cache ${CMAKE_BINARY_DIR}/reference-cache
        --sheet ${CMAKE_BINARY_DIR}/reference/${test_name}.${variant}.compare.png
      WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(${test} PROPERTIES LABELS reference TIMEOUT 600)
    foreach(entry ${expected_failures})
      if(entry MATCHES "^${relative}[ \t]+${variant}[ \t]")
        set_tests_properties(${test} PROPERTIES WILL_FAIL TRUE)
      endif()
    endforeach()
  endforeach()
endforeach()
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/reference)

# The picture must not depend on the thread count (blocks are rendered independently; caches are
# per thread): scenes with reflection, refraction, area lights and filtered shadows, 1 against 3 threads.
# tests/data/threads holds scenes that POV-Ray itself does not render the same twice (jitter), so
# that they cannot be reference scenes.
foreach(scene reflection_forms refraction_glass filtered_shadows lights_spot_fade camera_focal_blur)
  list(APPEND thread_scenes ${PROJECT_SOURCE_DIR}/scenes/${scene}.pov)
endforeach()
file(GLOB thread_only_scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/threads/*.pov)
foreach(path ${thread_scenes} ${thread_only_scenes})
  get_filename_component(scene ${path} NAME_WE)
  add_test(NAME threads.${scene}
    COMMAND ${CMAKE_COMMAND} -DPOVTRACE=$<TARGET_FILE:povtrace> -DSCENE=${path}
      -DOUT=${CMAKE_BINARY_DIR}/reference/${scene} -P ${CMAKE_CURRENT_SOURCE_DIR}/same_picture_any_threads.cmake)
endforeach()

# ---------------------------------------------------------------------------------------------------
# Conformance ratchet: every scene of Debian's povray-examples through povtrace and `povtrace compare`
# at 160x120; fails when any scene does worse than tests/conformance/status.tsv records (parse-error,
# crash, timeout < renders < close < match). Improvements pass; record them with
# `tools/conformance/run --update`. See tests/conformance/README.md. POV-Ray's pictures are cached in
# build/conformance-cache. Exit 77 means the corpus is not installed: the test is skipped.
add_test(NAME conformance
  COMMAND ${PROJECT_SOURCE_DIR}/tools/conformance/run --check --jobs 2
    --povtrace $<TARGET_FILE:povtrace> --cache ${CMAKE_BINARY_DIR}/conformance-cache)
# PROCESSORS 2: it keeps two cores busy, so that ctest -j does not crowd it into timeouts.
set_tests_properties(conformance PROPERTIES LABELS conformance TIMEOUT 1200 PROCESSORS 2 SKIP_RETURN_CODE 77)

# ---------------------------------------------------------------------------------------------------
# Golden tests of the scene language: each tests/golden/<area>/<name>.pov runs through povtrace, and its
# #debug output (or error position) must match the scene's "// expect" comments, which were taken from
# POV-Ray 3.7 itself (tests/golden/make_expectations.py; tests/golden/README.md).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(GOLDEN ${CMAKE_CURRENT_SOURCE_DIR}/golden)
file(GLOB golden_scenes CONFIGURE_DEPENDS ${GOLDEN}/*/*.pov)
set(golden_expected_failures_file ${GOLDEN}/expected_failures.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${golden_expected_failures_file})
file(STRINGS ${golden_expected_failures_file} golden_expected_failures REGEX "^[^#]")
foreach(scene ${golden_scenes})
  file(RELATIVE_PATH relative ${GOLDEN} ${scene})
  string(REGEX REPLACE "\\.pov$" "" name ${relative})
  string(REPLACE "/" "." name ${name})
  add_test(NAME golden.${name}
    COMMAND ${Python3_EXECUTABLE} ${GOLDEN}/run_golden.py --povtrace $<TARGET_FILE:povtrace> ${scene})
  set_tests_properties(golden.${name} PROPERTIES LABELS golden TIMEOUT 60)
  foreach(entry ${golden_expected_failures})
    if(entry MATCHES "^${relative}[ \t]")
      set_tests_properties(golden.${name} PROPERTIES WILL_FAIL TRUE)
    endif()
  endforeach()
endforeach()
# The expectations themselves, checked against the real POV-Ray (about 70 s). Its label does not
# contain "golden", so that `ctest -L golden` leaves it out.
find_program(POVRAY_EXECUTABLE povray)
if(POVRAY_EXECUTABLE)
  add_test(NAME golden_expectations.povray
    COMMAND ${Python3_EXECUTABLE} ${GOLDEN}/run_golden.py --povray --povray-binary ${POVRAY_EXECUTABLE} ${golden_scenes})
  set_tests_properties(golden_expectations.povray PROPERTIES LABELS povray_expectations TIMEOUT 900)
endif()
