# viper::compute — OpenCL context, buffer and kernel managers, the data model and the simulator
# base. Knows no physics method (layer 2 of docs/architecture.md).
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_kernel_sources.cpp)
viper_embed_kernels(OUTPUT ${embedded} ROOT ${VIPER_KERNEL_ROOT} SOURCES ${VIPER_KERNEL_FILES})

viper_add_library(viper_compute EXPORT_NAME compute
  FOLDERS ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/opencl
          ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_SOURCE_DIR}/simulator
  SOURCES ${embedded}
  PUBLIC_LIBS OpenCL::OpenCL Threads::Threads)
# clhpp configuration (docs/building.md: the 300/120 pair does not compile with Debian's snapshot).
# Public: a client that includes opencl/native.hpp must compile clhpp as the library did (the
# same inline cl:: classes, throwing), and it then needs nothing of its own.
target_compile_definitions(viper_compute PUBLIC CL_TARGET_OPENCL_VERSION=120
                           CL_HPP_TARGET_OPENCL_VERSION=120 CL_HPP_MINIMUM_OPENCL_VERSION=120
                           CL_HPP_ENABLE_EXCEPTIONS)
