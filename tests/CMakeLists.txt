# Tests mirror the source tree: tests/runtime/opencl tests libcompute/runtime/opencl, and so on.
# Each folder of *_test.cpp files becomes one GoogleTest executable, registered with ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# PoCL caches compiled kernels; keep that cache inside the build tree (docs/building.md).
# (One variable only: a list here would be split into separate test properties. Sanitizer
# options are compiled into the tests, see support/sanitizer_defaults.cpp.)
set(VIPER_TEST_ENVIRONMENT "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache")

function(viper_add_test_folder name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/sanitizer_defaults.cpp)
  target_link_libraries(${name} PRIVATE viper::simulators GTest::gtest GTest::gmock GTest::gtest_main
                        ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Reference data (experimental points, digitised curves): tests/data/.
  target_compile_definitions(${name} PRIVATE VIPER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  viper_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "${VIPER_TEST_ENVIRONMENT}" TIMEOUT 300)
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
if(VIPER_SANITIZE)
  # The typed tests over every element type are the slowest file to compile: 130 s at -O1 with
  # the sanitizers, 60 s at -O0, which is plenty for host-only tests of this size.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/runtime/data/attribute_test.cpp
                              PROPERTIES COMPILE_OPTIONS -O0)
endif()
viper_add_test_folder(runtime_simulator_tests runtime/simulator)
viper_add_test_folder(integrators_tests integrators)
viper_add_test_folder(broadphase_tests broadphase)
viper_add_test_folder(simulators_dem_tests simulators/dem)
viper_add_test_folder(simulators_scene_tests simulators/scene)
viper_add_test_folder(simulators_output_tests simulators/output)
viper_add_test_folder(simulators_sph_tests simulators/sph)
viper_add_test_folder(simulators_labsphere_tests simulators/labsphere)
viper_add_test_folder(simulators_particle_tests simulators/particle)
add_subdirectory(golden)
add_subdirectory(install)
add_subdirectory(cli)
if(VIPER_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
