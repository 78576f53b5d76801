// gl_textures.hpp — texture and framebuffer helpers shared by the viewer's renderers.
#pragma once

#include <initializer_list>

#include "viewer/detail/gl.hpp"

namespace viper::viewer::detail {

// A 2D texture of the given format, nearest filtering, clamped to the edge, contents undefined.
GLuint make_texture(GLenum internal_format, int width, int height, GLenum format, GLenum type);

// Throws viper::Error naming `what` and the status when the bound framebuffer is incomplete.
void check_framebuffer(const char* what);

// A framebuffer drawing into the 2D textures `colours` (attachments 0, 1, …) and `depth` (0:
// none); without colours it draws and reads no colour (depth maps). Left bound; Error naming
// `what` when incomplete.
GLuint make_framebuffer(const char* what, std::initializer_list<GLuint> colours, GLuint depth = 0);

}  // namespace viper::viewer::detail
