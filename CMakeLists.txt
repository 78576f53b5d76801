cmake_minimum_required(VERSION 3.25)
project(viper VERSION 0.1.0 DESCRIPTION "Portable OpenCL kernels for interactive particle physics"
        LANGUAGES CXX)

# ---- options -------------------------------------------------------------------------------------
option(VIPER_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(VIPER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VIPER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VIPER_BUILD_BENCHMARKS "Build the Google Benchmark suites (bench/)" ON)
option(VIPER_BUILD_VIEWER "Build the OpenGL viewer (viewer/, `viper view`)" ON)
option(VIPER_BUILD_FUZZERS "Build the libFuzzer targets (fuzz/, clang only: the fuzz preset)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
include(cmake/ViperWarnings.cmake)
include(cmake/ViperKernels.cmake)
include(cmake/ViperLibrary.cmake)

# ---- dependencies (Debian 12 packages, see setup.sh) ---------------------------------------------
find_package(OpenCL 1.2 REQUIRED)
find_package(Threads REQUIRED)

# ---- the library, bottom layer first (docs/architecture.md) -------------------------------------
add_subdirectory(kernels)
add_subdirectory(libcompute)  # runtime (layer 2), simulators (4), cli (5)
add_subdirectory(integrators)
add_subdirectory(broadphase)
if(VIPER_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()

if(VIPER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VIPER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VIPER_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(fuzz)
endif()

# ---- install + package config so other projects can find_package(viper) --------------------------
include(CMakePackageConfigHelpers)
# (each library's targets are exported by viper_add_library, cmake/ViperLibrary.cmake)
configure_package_config_file(cmake/viperConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/viperConfig.cmake INSTALL_DESTINATION ${VIPER_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/viperConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/viperConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/viperConfigVersion.cmake
        DESTINATION ${VIPER_CMAKE_DIR})
