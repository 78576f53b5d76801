# run(COMMAND...): runs one step of an install test script, prints what it wrote, fails the test
# on a non-zero exit, and leaves the text in `output` for the caller to check.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()
