// shader_sources.hpp — the GLSL sources of the viewer, embedded at build time.
//
// Every file under viewer/shaders/ is compiled into viper::viewer by the mechanism that embeds
// the OpenCL kernels (cmake/embed_kernels.cmake) and addressed by its file name, e.g.
// "sphere.frag". Shared pieces (camera.glsl, shading.glsl, colour_map.glsl) are pulled in with
// `#include "name"` lines, resolved here, so no file is read at run time.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace viper::viewer {

struct ShaderSource {
    std::string_view path;  // relative to viewer/shaders/, e.g. "sphere.geom"
    std::string_view text;
};

// All embedded shader sources, sorted by path.
const std::vector<ShaderSource>& shader_sources();

// The text of one source; throws viper::Error naming the path and the known ones.
std::string_view shader_source(std::string_view path);

// `#version 330 core`, then `defines` (lines such as "#define DEPTH_ONLY"), then the source with
// its `#include "x"` lines replaced by the files (each file once). Unknown includes throw
// viper::Error naming the including file and line.
std::string assemble_shader(std::string_view path, std::string_view defines = {});

namespace detail {
const std::vector<ShaderSource>& embedded_shader_sources();
}  // namespace detail

}  // namespace viper::viewer
