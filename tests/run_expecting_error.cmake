# Runs povtrace on bad input and checks that it fails the way a user should see it fail:
# a non-zero exit status, a message matching EXPECT (a regular expression) on stderr, no crash,
# and no output file left behind.
#   cmake -DPOVTRACE=... -DWORKDIR=... -DARGS="a;b" -DEXPECT=regex -DOUTPUT=file -P run_expecting_error.cmake
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
execute_process(COMMAND ${POVTRACE} ${ARGS}
  WORKING_DIRECTORY ${WORKDIR}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  TIMEOUT 60)
if(status EQUAL 0)
  message(FATAL_ERROR "povtrace succeeded on bad input; stderr:\n${err}")
endif()
if(NOT status MATCHES "^[0-9]+$" OR status GREATER 125)
  message(FATAL_ERROR "povtrace did not exit cleanly (${status}); stderr:\n${err}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "stderr does not match '${EXPECT}':\n${err}")
endif()
if(OUTPUT AND EXISTS ${WORKDIR}/${OUTPUT})
  message(FATAL_ERROR "povtrace left ${OUTPUT} behind after an error")
endif()
file(GLOB leftovers ${WORKDIR}/*.partial* ${WORKDIR}/.*.partial*)
if(leftovers)
  message(FATAL_ERROR "povtrace left partial files: ${leftovers}")
endif()
message(STATUS "failed as expected:\n${err}")
