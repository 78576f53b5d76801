// fullscreen_triangle.hpp — the one triangle that covers the viewport, for the screen-space
// passes (lighting, ambient occlusion, halo, blur, stereo, the fluid's ray march).
#pragma once

#include "viewer/detail/gl.hpp"

namespace viper::viewer::detail {

// fullscreen.vert makes the triangle's corners from gl_VertexID alone; the core profile still
// wants a vertex array bound, an empty one.
class FullscreenTriangle {
  public:
    FullscreenTriangle() { glGenVertexArrays(1, &vao_); }
    ~FullscreenTriangle() { glDeleteVertexArrays(1, &vao_); }
    FullscreenTriangle(const FullscreenTriangle&) = delete;
    FullscreenTriangle& operator=(const FullscreenTriangle&) = delete;

    // Draws with the program in use into the bound framebuffer; leaves the vertex array bound.
    void draw() const {
        glBindVertexArray(vao_);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }

  private:
    GLuint vao_ = 0;
};

}  // namespace viper::viewer::detail
