#include "viewer/detail/gl_textures.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "libcompute/runtime/error.hpp"

namespace viper::viewer::detail {

GLuint make_texture(GLenum internal_format, int width, int height, GLenum format, GLenum type) {
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), width, height, 0, format, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return texture;
}

void check_framebuffer(const char* what) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char hex[16];
        std::snprintf(hex, sizeof hex, "%04x", status);
        throw Error(std::string("the ") + what + " framebuffer is incomplete (status 0x" + hex +
                    ")");
    }
}

GLuint make_framebuffer(const char* what, std::initializer_list<GLuint> colours, GLuint depth) {
    GLuint framebuffer = 0;
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    std::vector<GLenum> buffers;
    for (GLuint colour : colours) {
        const auto attachment = GLenum(GL_COLOR_ATTACHMENT0 + buffers.size());
        glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, colour, 0);
        buffers.push_back(attachment);
    }
    if (depth)
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
    // One colour attachment is drawn by default; several must be named, none switched off.
    if (buffers.size() > 1) {
        glDrawBuffers(GLsizei(buffers.size()), buffers.data());
    } else if (buffers.empty()) {
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
    }
    check_framebuffer(what);
    return framebuffer;
}

}  // namespace viper::viewer::detail
