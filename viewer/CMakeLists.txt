# viper::viewer — the GLFW/OpenGL 3.3 viewer (layer 5 of docs/architecture.md: nothing below includes it).
# Shaders are files under shaders/, embedded at build time like the OpenCL kernels.
find_package(OpenGL REQUIRED)
find_package(GLEW REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

file(GLOB VIPER_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.geom ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_shader_sources.cpp)
viper_embed_kernels(OUTPUT ${embedded} ROOT ${CMAKE_CURRENT_SOURCE_DIR}/shaders
                    SOURCES ${VIPER_SHADER_FILES} INCLUDE viewer/shader_sources.hpp
                    NAMESPACE viper::viewer::detail TYPE ShaderSource
                    FUNCTION embedded_shader_sources)

# Not installed or exported: the package (find_package(viper)) is the kernels and the compute
# layers; the viewer is an application part and brings GL dependencies a kernel user does not need.
file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(viper_viewer STATIC ${viewer_sources} ${embedded})
add_library(viper::viewer ALIAS viper_viewer)
target_compile_features(viper_viewer PUBLIC cxx_std_20)
target_include_directories(viper_viewer PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(viper_viewer PUBLIC viper::compute viper::steering glm::glm
                      PRIVATE GLEW::GLEW OpenGL::GL glfw PkgConfig::STB
                              nlohmann_json::nlohmann_json)
target_compile_definitions(viper_viewer PUBLIC GLM_FORCE_CXX17)
viper_set_warnings(viper_viewer)

# `viper view`: the viewer's subcommand of the one `viper` command (libcompute/cli).
target_sources(viper PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli/view_command.cpp)
target_link_libraries(viper PRIVATE viper_viewer viper::speech)
