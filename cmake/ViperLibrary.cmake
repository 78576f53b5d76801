# viper_add_library(<target> EXPORT_NAME <name> FOLDERS <dir>... [SOURCES <extra>...]
#                   [PUBLIC_LIBS <lib>...] [PRIVATE_LIBS <lib>...])
#
# One library per layer (docs/architecture.md): its sources are the *.cpp files of the given folders, its
# public headers the *.hpp files there (installed under include/viper/<path>, private detail/
# headers excepted). Exported as viper::<EXPORT_NAME>, in an export set of its own
# (lib/cmake/viper/viper-<EXPORT_NAME>-targets.cmake), so that the package config loads a
# component with the dependencies of that component only (cmake/viperConfig.cmake.in).
set(VIPER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/viper)

function(viper_add_library target)
  cmake_parse_arguments(ARG "" "EXPORT_NAME" "FOLDERS;SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(sources ${ARG_SOURCES})
  set(headers)
  foreach(folder IN LISTS ARG_FOLDERS)
    file(GLOB folder_sources CONFIGURE_DEPENDS ${folder}/*.cpp)
    file(GLOB folder_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${folder}/*.hpp)
    list(APPEND sources ${folder_sources})
    list(APPEND headers ${folder_headers})
  endforeach()
  list(FILTER headers EXCLUDE REGEX "/detail/")
  if(NOT sources)  # a layer whose first sources are still to come
    set(sources ${CMAKE_CURRENT_BINARY_DIR}/${target}_no_sources.cpp)
    file(WRITE ${sources} "// ${target} has no sources yet\n")
  endif()

  add_library(${target} ${sources})
  add_library(viper::${ARG_EXPORT_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_EXPORT_NAME})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/viper>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  viper_set_warnings(${target})

  install(TARGETS ${target} EXPORT viper-${ARG_EXPORT_NAME}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT viper-${ARG_EXPORT_NAME}-targets NAMESPACE viper:: DESTINATION ${VIPER_CMAKE_DIR})
  foreach(header IN LISTS headers)
    get_filename_component(dir ${header} DIRECTORY)
    install(FILES ${PROJECT_SOURCE_DIR}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/viper/${dir})
  endforeach()
endfunction()
