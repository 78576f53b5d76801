# Script mode: install, configure the example against the install prefix, build it, run it.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}")
  endif()
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${EXAMPLE_BUILD})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
foreach(installed include/viper/libcompute/runtime/opencl/context.hpp
                  include/viper/kernels/common/viper_shared.h
                  share/viper/kernels/common/self_check.cl lib/cmake/viper/viperConfig.cmake)
  if(NOT EXISTS ${PREFIX}/${installed})
    message(FATAL_ERROR "install is missing ${installed}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${EXAMPLE_BUILD} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${EXAMPLE_BUILD})
run(${EXAMPLE_BUILD}/link_kernels)
