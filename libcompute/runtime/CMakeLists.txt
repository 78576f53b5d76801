# viper::compute — OpenCL context, buffer and kernel managers, the data model and the simulator
# base. Knows no physics method (SPEC.md, layering rule 2).
file(GLOB VIPER_RUNTIME_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/opencl/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/data/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/simulator/*.cpp)
file(GLOB_RECURSE VIPER_RUNTIME_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)

set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_kernel_sources.cpp)
viper_embed_kernels(OUTPUT ${embedded} ROOT ${VIPER_KERNEL_ROOT} SOURCES ${VIPER_KERNEL_FILES})

add_library(viper_compute ${VIPER_RUNTIME_SOURCES} ${embedded})
add_library(viper::compute ALIAS viper_compute)
set_target_properties(viper_compute PROPERTIES EXPORT_NAME compute OUTPUT_NAME viper_compute)
target_compile_features(viper_compute PUBLIC cxx_std_20)
# clhpp configuration (TOOLCHAIN.md: the 300/120 pair does not compile with Debian's snapshot).
target_compile_definitions(viper_compute PRIVATE CL_HPP_TARGET_OPENCL_VERSION=120
                           CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_HPP_ENABLE_EXCEPTIONS)
target_compile_definitions(viper_compute PUBLIC CL_TARGET_OPENCL_VERSION=120)
target_include_directories(viper_compute PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/viper>)
target_link_libraries(viper_compute PUBLIC OpenCL::OpenCL Threads::Threads)
viper_set_warnings(viper_compute)

install(TARGETS viper_compute EXPORT viperTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
list(FILTER VIPER_RUNTIME_HEADERS EXCLUDE REGEX "/detail/")  # private headers stay private
foreach(header IN LISTS VIPER_RUNTIME_HEADERS)
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/viper/${dir})
endforeach()
