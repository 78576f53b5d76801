# Script mode: configures and builds tests/install/headers against the package in PREFIX.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}")
  endif()
endfunction()
file(REMOVE_RECURSE ${CLIENT_BUILD})
run(${CMAKE_COMMAND} -S ${CLIENT_DIR} -B ${CLIENT_BUILD} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Debug)
run(${CMAKE_COMMAND} --build ${CLIENT_BUILD})
message("headers-alone: OK")
