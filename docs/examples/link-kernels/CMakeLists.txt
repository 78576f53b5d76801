# A tiny external project that links viper's runtime through the installed package and loads
# one of the installed kernels:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<viper install prefix> && cmake --build build
# It needs the compute component only, so neither Eigen3 nor nlohmann_json (docs/building.md).
cmake_minimum_required(VERSION 3.25)
project(link_kernels LANGUAGES CXX)

find_package(viper 0.1 REQUIRED COMPONENTS compute)
if(NOT EXISTS ${viper_KERNEL_DIR}/common/self_check.cl)
  message(FATAL_ERROR "viper_KERNEL_DIR (${viper_KERNEL_DIR}) holds no installed kernels")
endif()

add_executable(link_kernels main.cpp)
target_link_libraries(link_kernels PRIVATE viper::compute)
target_compile_definitions(link_kernels PRIVATE VIPER_KERNEL_DIR="${viper_KERNEL_DIR}")
