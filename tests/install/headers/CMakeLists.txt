# An out-of-tree client that includes every installed header alone: one generated one-line
# translation unit per header under <prefix>/include/viper, compiled against the installed
# package with the usage requirements of the one component the header belongs to (a runtime
# header with viper::compute only, so it cannot lean on Eigen3 or nlohmann_json). The viper
# headers are not treated as system headers here, so they must also compile without warnings.
#   cmake -S tests/install/headers -B <build> -DCMAKE_PREFIX_PATH=<viper install prefix>
cmake_minimum_required(VERSION 3.25)
project(viper_installed_headers LANGUAGES CXX)

find_package(viper 0.1 REQUIRED COMPONENTS compute integrators broadphase simulators steering)
set(CMAKE_NO_SYSTEM_FROM_IMPORTED ON)

# The component each folder of headers belongs to (cmake/viperConfig.cmake.in).
set(component_of_libcompute/runtime compute)
set(component_of_kernels compute)
set(component_of_integrators integrators)
set(component_of_broadphase broadphase)
set(component_of_libcompute/simulators simulators)
set(component_of_libcompute/steering steering)

file(GLOB_RECURSE headers RELATIVE ${viper_INCLUDE_DIR} ${viper_INCLUDE_DIR}/*.hpp
     ${viper_INCLUDE_DIR}/*.h)
list(LENGTH headers header_count)
if(header_count EQUAL 0)
  message(FATAL_ERROR "no headers under ${viper_INCLUDE_DIR}")
endif()
foreach(header IN LISTS headers)
  set(component)
  foreach(folder libcompute/runtime libcompute/simulators libcompute/steering kernels integrators
                 broadphase)
    if(header MATCHES "^${folder}/")
      set(component ${component_of_${folder}})
    endif()
  endforeach()
  if(NOT component)
    message(FATAL_ERROR "installed header ${header} belongs to no component")
  endif()
  string(MAKE_C_IDENTIFIER ${header} name)
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/alone/${name}.cpp)
  file(CONFIGURE OUTPUT ${unit} CONTENT "#include \"${header}\"\n")
  list(APPEND units_${component} ${unit})
endforeach()

foreach(component compute integrators broadphase simulators steering)
  add_library(headers_of_${component} OBJECT ${units_${component}})
  target_link_libraries(headers_of_${component} PRIVATE viper::${component})
  # Parsing is what is tested: no code generation (a cold build of 64 headers took 3 minutes
  # at -O3 on two cores).
  target_compile_options(headers_of_${component} PRIVATE -Wall -Wextra -Wpedantic -Werror
                         -fsyntax-only)
endforeach()
message(STATUS "viper_installed_headers: ${header_count} headers, each compiled alone")
