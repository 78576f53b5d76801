# Script mode: configures docs/examples/link-kernels against the package installed in PREFIX on
# a machine as a client of viper::compute alone sees it (Eigen3 and nlohmann_json cannot be
# found), builds it and runs it. The example loads an installed kernel through
# viper_KERNEL_DIR, which must lie in PREFIX.
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)

file(REMOVE_RECURSE ${EXAMPLE_BUILD})
run(${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${EXAMPLE_BUILD} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON)
run(${CMAKE_COMMAND} --build ${EXAMPLE_BUILD})
run(${EXAMPLE_BUILD}/link_kernels)
string(FIND "${output}" "kernels from ${PREFIX}/share/viper/kernels" at)
if(at EQUAL -1)
  message(FATAL_ERROR "link_kernels did not load its kernel from ${PREFIX}/share/viper/kernels")
endif()
