# The installed package works for other projects: install viper into a prefix inside the build
# tree (not /usr), then configure, build and run out-of-tree clients against it. Skipped in
# sanitizer builds, whose static libraries need the sanitizer runtime the clients do not link.
if(VIPER_SANITIZE)
  return()
endif()
set(prefix ${PROJECT_BINARY_DIR}/test-install)
add_test(NAME install.prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP viper_installed TIMEOUT 300)

# A client of viper::compute alone, on a machine without Eigen3 and nlohmann_json, that loads
# an installed kernel through viper_KERNEL_DIR.
add_test(NAME install.link_kernels_example
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix}
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/docs/examples/link-kernels
                 -DEXAMPLE_BUILD=${PROJECT_BINARY_DIR}/test-link-kernels
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/link_kernels_example.cmake)
set_tests_properties(install.link_kernels_example PROPERTIES
  FIXTURES_REQUIRED viper_installed ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 600
  PASS_REGULAR_EXPRESSION "link-kernels: OK")

# viper::simulators without Eigen3 is refused naming it; viper::compute alone is not.
add_test(NAME install.missing_dependency_is_named
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix}
                 -DCLIENT_BUILD=${PROJECT_BINARY_DIR}/test-missing-dependency
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/missing_dependency.cmake)
set_tests_properties(install.missing_dependency_is_named PROPERTIES
  FIXTURES_REQUIRED viper_installed TIMEOUT 300 PASS_REGULAR_EXPRESSION "missing-dependency: OK")

# Every installed header compiles alone (tests/install/headers).
add_test(NAME install.every_header_compiles_alone
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix}
                 -DCLIENT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/headers
                 -DCLIENT_BUILD=${PROJECT_BINARY_DIR}/test-installed-headers
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/headers_alone.cmake)
set_tests_properties(install.every_header_compiles_alone PROPERTIES
  FIXTURES_REQUIRED viper_installed TIMEOUT 900 PASS_REGULAR_EXPRESSION "headers-alone: OK")

# docs/kernels.md's worked example: docs/examples/pyopencl/dem_step.py drives the installed DEM
# kernels from pyopencl and must reach the bits DemSimulator reaches (dem_step_reference writes
# the scene and DemSimulator's result). Debian's python3-pyopencl serves /usr/bin/python3, so
# that one is looked for first; without pyopencl the script exits 77 and the test is skipped.
add_executable(dem_step_reference dem_step_reference.cpp)
target_link_libraries(dem_step_reference PRIVATE viper::simulators)
viper_set_warnings(dem_step_reference)
find_program(VIPER_PYOPENCL_PYTHON NAMES python3 HINTS /usr/bin)
set(scene ${PROJECT_BINARY_DIR}/test-pyopencl/dem_step_scene.json)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/test-pyopencl)
add_test(NAME install.dem_step_reference COMMAND dem_step_reference ${scene})
set_tests_properties(install.dem_step_reference PROPERTIES FIXTURES_SETUP dem_step_scene
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 300)
add_test(NAME install.pyopencl_dem_step_matches_dem_simulator
         COMMAND ${VIPER_PYOPENCL_PYTHON} ${PROJECT_SOURCE_DIR}/docs/examples/pyopencl/dem_step.py
                 --kernels ${prefix}/share/viper/kernels --scene ${scene} --compare)
set_tests_properties(install.pyopencl_dem_step_matches_dem_simulator PROPERTIES
  FIXTURES_REQUIRED "viper_installed;dem_step_scene" ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  TIMEOUT 300 SKIP_RETURN_CODE 77 PASS_REGULAR_EXPRESSION "the same bits as DemSimulator")

# docs/kernels.md's signatures and struct tables are those of the installed kernels.
add_test(NAME install.kernel_reference_matches_the_kernels
         COMMAND ${CMAKE_COMMAND} -DKERNEL_DIR=${prefix}/share/viper/kernels
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/kernels.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/kernel_reference.cmake)
set_tests_properties(install.kernel_reference_matches_the_kernels PROPERTIES
  FIXTURES_REQUIRED viper_installed TIMEOUT 120 PASS_REGULAR_EXPRESSION "kernel-reference: OK")
