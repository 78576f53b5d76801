// text_overlay.hpp — the overlay's text (FPS, steps/s, messages): lines of the 5×7 bitmap font
// (bitmap_font.hpp) blended over the image, top left, 2× scaled.
#pragma once

#include <string>
#include <vector>

#include "viewer/detail/gl.hpp"
#include "viewer/detail/gl_program.hpp"

namespace viper::viewer::detail {

class TextOverlay {
  public:
    TextOverlay();  // the font atlas
    ~TextOverlay();
    TextOverlay(const TextOverlay&) = delete;
    TextOverlay& operator=(const TextOverlay&) = delete;

    // Draws `lines` into `framebuffer` (width × height pixels). Characters outside 32..126
    // show as '?'.
    void draw(const std::vector<std::string>& lines, GLuint framebuffer, int width, int height);

  private:
    Program program_{"text overlay",
                     {{GL_VERTEX_SHADER, "text.vert"}, {GL_FRAGMENT_SHADER, "text.frag"}}};
    GLuint vao_ = 0, vertices_ = 0, font_ = 0;
};

}  // namespace viper::viewer::detail
