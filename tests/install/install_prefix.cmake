# Script mode: installs the build tree into PREFIX (a temporary prefix, not /usr, so that a
# config which computed its paths from another package's prefix would be caught) and checks
# that the files clients rely on are there.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "install into ${PREFIX} failed (${status}): ${err}")
endif()
foreach(installed include/viper/libcompute/runtime/opencl/context.hpp
                  include/viper/libcompute/runtime/opencl/native.hpp
                  include/viper/kernels/common/viper_shared.h
                  share/viper/kernels/common/self_check.cl share/viper/kernels/dem/dem.cl
                  lib/cmake/viper/viperConfig.cmake lib/cmake/viper/viper-compute-targets.cmake
                  lib/cmake/viper/viper-simulators-targets.cmake
                  lib/cmake/viper/viper-steering-targets.cmake
                  include/viper/libcompute/steering/session.hpp)
  if(NOT EXISTS ${PREFIX}/${installed})
    message(FATAL_ERROR "install is missing ${installed}")
  endif()
endforeach()
message("installed into ${PREFIX}")
