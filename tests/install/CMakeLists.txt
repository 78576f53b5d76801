# The installed package works for another project: install viper into the build tree, then
# configure, build and run docs/examples/link-kernels against it. Skipped in sanitizer builds,
# whose static library needs the sanitizer runtime the example does not link.
if(VIPER_SANITIZE)
  return()
endif()
add_test(NAME install.link_kernels_example
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DPREFIX=${PROJECT_BINARY_DIR}/test-install
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/docs/examples/link-kernels
                 -DEXAMPLE_BUILD=${PROJECT_BINARY_DIR}/test-link-kernels
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/link_kernels_example.cmake)
set_tests_properties(install.link_kernels_example PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 600
  PASS_REGULAR_EXPRESSION "link-kernels: OK")
