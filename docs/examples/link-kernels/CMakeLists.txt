# A tiny external project that links viper's kernels through the installed package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<viper install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(link_kernels LANGUAGES CXX)

find_package(viper 0.1 REQUIRED)

add_executable(link_kernels main.cpp)
target_link_libraries(link_kernels PRIVATE viper::compute)
