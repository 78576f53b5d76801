# Script mode: a client that asks for viper::simulators on a machine without Eigen3 is refused
# at configure time, and the message names what is missing; the same client asking for compute
# alone configures.
set(client ${CLIENT_BUILD}/source)
file(REMOVE_RECURSE ${CLIENT_BUILD})
file(WRITE ${client}/CMakeLists.txt "cmake_minimum_required(VERSION 3.25)
project(needs_simulators LANGUAGES CXX)
find_package(viper 0.1 REQUIRED COMPONENTS \${COMPONENTS})
")
function(configure components)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${client} -B ${CLIENT_BUILD}/${components}
                          -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${PREFIX} -DCOMPONENTS=${components}
                          -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(status ${status} PARENT_SCOPE)
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

configure(simulators)
if(status EQUAL 0)
  message(FATAL_ERROR "viper::simulators was found without Eigen3:\n${output}")
endif()
string(FIND "${output}" "viper::simulators needs Eigen3 3.3, not found" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the refusal does not name Eigen3:\n${output}")
endif()
configure(compute)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "viper::compute alone needed Eigen3:\n${output}")
endif()
message("missing-dependency: OK")
