# Device code: OpenCL C 1.2 sources. They are embedded into viper::compute at build time
# (libcompute/runtime/CMakeLists.txt) and installed as plain files for users of the kernels.
file(GLOB_RECURSE VIPER_KERNEL_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cl ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(VIPER_KERNEL_FILES ${VIPER_KERNEL_FILES} PARENT_SCOPE)
set(VIPER_KERNEL_ROOT ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)

install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/viper/kernels
        FILES_MATCHING PATTERN "*.cl" PATTERN "*.h")
# The shared struct header is also a host header: install it beside the C++ headers.
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/common/viper_shared.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/viper/kernels/common)
