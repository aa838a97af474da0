# Renders SCENE with 1 and with 3 threads (anti-aliased, so that supersampling decisions are covered
# too) and fails unless the two files are byte for byte the same.
foreach(threads 1 3)
  execute_process(COMMAND ${POVTRACE} +I${SCENE} +W160 +H120 +A0.3 -D -P +FN +WT${threads} +O${OUT}.wt${threads}.png
    RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "povtrace failed on ${SCENE} with +WT${threads}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}.wt1.png ${OUT}.wt3.png RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${SCENE}: the picture depends on the thread count")
endif()
