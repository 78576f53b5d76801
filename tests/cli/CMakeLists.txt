# The `viper` command as a user runs it.
add_test(NAME cli.info_runs_the_self_check COMMAND viper info --elements 65536)
set_tests_properties(cli.info_runs_the_self_check PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "self-check: PASSED")

# With no OpenCL platform registered (ocl-icd reads vendors from OCL_ICD_VENDORS), the error
# says so and how to install PoCL.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/no-opencl-vendors)
add_test(NAME cli.info_without_opencl_explains_how_to_install_pocl COMMAND viper info)
set_tests_properties(cli.info_without_opencl_explains_how_to_install_pocl PROPERTIES
  ENVIRONMENT "OCL_ICD_VENDORS=${CMAKE_CURRENT_BINARY_DIR}/no-opencl-vendors"
  PASS_REGULAR_EXPRESSION "no OpenCL platform found.*apt-get install pocl-opencl-icd")

add_test(NAME cli.unknown_device_lists_the_devices COMMAND viper info --device no-such-device)
set_tests_properties(cli.unknown_device_lists_the_devices PROPERTIES
  ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "device selector 'no-such-device'.*Devices:")
