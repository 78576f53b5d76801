# Script mode: configures and builds tests/install/headers against the package in PREFIX.
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)
file(REMOVE_RECURSE ${CLIENT_BUILD})
run(${CMAKE_COMMAND} -S ${CLIENT_DIR} -B ${CLIENT_BUILD} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Debug)
run(${CMAKE_COMMAND} --build ${CLIENT_BUILD})
message("headers-alone: OK")
