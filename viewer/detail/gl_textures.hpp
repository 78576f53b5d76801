// gl_textures.hpp — texture and framebuffer helpers shared by the viewer's renderers.
#pragma once

#include "viewer/detail/gl.hpp"

namespace viper::viewer::detail {

// A 2D texture of the given format, nearest filtering, clamped to the edge, contents undefined.
GLuint make_texture(GLenum internal_format, int width, int height, GLenum format, GLenum type);

// Throws viper::Error naming `what` and the status when the bound framebuffer is incomplete.
void check_framebuffer(const char* what);

}  // namespace viper::viewer::detail
