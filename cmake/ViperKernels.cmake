# Embeds OpenCL C sources into a generated C++ translation unit, so the library needs no runtime
# file lookup (the same files are also installed under share/viper/kernels for readers and users
# who build them with their own host code).
#
#   viper_embed_kernels(OUTPUT <file.cpp> ROOT <dir> SOURCES <a.cl> <b.h> ...)
#
# Each source is registered under its path relative to ROOT ("common/viper_shared.h"), which is
# also the name kernels use in their #include lines.
#
# The viewer embeds its GLSL shaders the same way, naming the table's header, namespace, type and
# function (defaults: the kernel table of libcompute/runtime/opencl/kernel_sources.hpp):
#   viper_embed_kernels(OUTPUT ... ROOT ... SOURCES ... INCLUDE viewer/shader_sources.hpp
#                       NAMESPACE viper::viewer::detail TYPE ShaderSource
#                       FUNCTION embedded_shader_sources)
set(VIPER_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_kernels.cmake)

function(viper_embed_kernels)
  cmake_parse_arguments(ARG "" "OUTPUT;ROOT;INCLUDE;NAMESPACE;TYPE;FUNCTION" "SOURCES" ${ARGN})
  set(table_args)
  foreach(key INCLUDE NAMESPACE TYPE FUNCTION)
    if(ARG_${key})
      list(APPEND table_args -D${key}=${ARG_${key}})
    endif()
  endforeach()
  set(relative)
  foreach(src IN LISTS ARG_SOURCES)
    file(RELATIVE_PATH rel ${ARG_ROOT} ${src})
    list(APPEND relative ${rel})
  endforeach()
  string(REPLACE ";" "|" relative_arg "${relative}")
  add_custom_command(
    OUTPUT ${ARG_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DROOT=${ARG_ROOT} "-DSOURCES=${relative_arg}" -DOUTPUT=${ARG_OUTPUT}
            ${table_args} -P ${VIPER_EMBED_SCRIPT}
    DEPENDS ${ARG_SOURCES} ${VIPER_EMBED_SCRIPT}
    COMMENT "Embedding the sources under ${ARG_ROOT}"
    VERBATIM)
endfunction()
