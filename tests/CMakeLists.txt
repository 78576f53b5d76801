# Tests mirror the source tree: tests/runtime/opencl tests libcompute/runtime/opencl, and so on.
# Each folder of *_test.cpp files becomes one GoogleTest executable, registered with ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# PoCL caches compiled kernels; keep that cache inside the build tree (docs/building.md).
# (One variable only: a list here would be split into separate test properties. Sanitizer
# options are compiled into every executable, see cmake/sanitizer_defaults.cpp.)
set(VIPER_TEST_ENVIRONMENT "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache")

# How a GoogleTest executable is compiled and registered; every test executable goes through
# here (this folder, golden/, viewer/). Test code is harness code, compiled for a short build
# while the library it tests keeps the build type's flags (figures: one test file, 2 cores):
#  - optimised builds: -Og (10 s against 13 s at -O1 and 21 s at -O3);
#  - sanitizer builds: -O0 with AddressSanitizer alone (12 s against 18 s with UBSan too, and
#    38 s at -O1). UBSan checks the library and the executables, whose code is compiled with it;
#    a library template instantiated only in a test is not UB-checked there. A folder whose tests
#    run heavy host-side code of their own passes HEAVY_HOST_CODE and keeps the build's level.
#  - With VIPER_TEST_EACH_CASE (default) ctest runs every test case in its own process, so a
#    failure is named by ctest. The asan preset turns it off: one process per executable saves
#    the sanitizer start-up and the kernel builds of ~1000 processes (gtest still names failures).
option(VIPER_TEST_EACH_CASE "Register every GoogleTest case with ctest (else one test per executable)" ON)
function(viper_register_gtest target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "HEAVY_HOST_CODE" "TIMEOUT" "")
  if(VIPER_SANITIZE)
    target_compile_options(${target} PRIVATE -fno-sanitize=undefined)
    if(NOT arg_HEAVY_HOST_CODE)
      target_compile_options(${target} PRIVATE -O0)
    endif()
  elseif(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$" AND NOT arg_HEAVY_HOST_CODE)
    target_compile_options(${target} PRIVATE -Og)
  endif()
  if(VIPER_TEST_EACH_CASE)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT ${arg_TIMEOUT})
  else()
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 1800)
  endif()
endfunction()

function(viper_add_test_folder name folder)
  cmake_parse_arguments(PARSE_ARGV 2 arg "HEAVY_HOST_CODE" "" "")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE viper::simulators GTest::gtest GTest::gmock GTest::gtest_main
                        ${arg_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Reference data (experimental points, digitised curves): tests/data/.
  target_compile_definitions(${name} PRIVATE VIPER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  viper_set_warnings(${name})
  if(arg_HEAVY_HOST_CODE)
    viper_register_gtest(${name} TIMEOUT 300 HEAVY_HOST_CODE)
  else()
    viper_register_gtest(${name} TIMEOUT 300)
  endif()
endfunction()

viper_add_test_folder(runtime_opencl_tests runtime/opencl)
# Every kernel program also compiles without warnings for PoCL's kernel libraries of narrower x86
# targets (docs/building.md, "Other CPU targets"), each as library:the device it must give.
foreach(variant sse2:athlon64 avx:sandybridge)
  string(REPLACE ":" ";" variant ${variant})
  list(GET variant 0 library)
  list(GET variant 1 device)
  add_test(NAME runtime.opencl.KernelWarnings.pocl_${library}
           COMMAND runtime_opencl_tests --gtest_filter=KernelWarnings.*)
  set_tests_properties(runtime.opencl.KernelWarnings.pocl_${library} PROPERTIES TIMEOUT 300
    ENVIRONMENT "POCL_KERNELLIB_NAME=${library};VIPER_EXPECTED_DEVICE=${device};POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache-${library}")
endforeach()
viper_add_test_folder(runtime_data_tests runtime/data)
viper_add_test_folder(runtime_simulator_tests runtime/simulator)
viper_add_test_folder(integrators_tests integrators)
viper_add_test_folder(broadphase_tests broadphase HEAVY_HOST_CODE)
viper_add_test_folder(simulators_dem_tests simulators/dem)
viper_add_test_folder(simulators_scene_tests simulators/scene)
viper_add_test_folder(simulators_output_tests simulators/output)
viper_add_test_folder(simulators_sph_tests simulators/sph)
viper_add_test_folder(simulators_labsphere_tests simulators/labsphere)
viper_add_test_folder(simulators_particle_tests simulators/particle)
viper_add_test_folder(steering_tests steering viper::steering)
viper_add_test_folder(steering_speech_tests steering/speech viper::speech viper::steering)
add_subdirectory(golden)
add_subdirectory(install)
add_subdirectory(cli)
if(VIPER_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
