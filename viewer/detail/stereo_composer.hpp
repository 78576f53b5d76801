// stereo_composer.hpp — stereoscopy (thesis §4.6): the two eyes' images, each rendered whole by
// the Renderer and kept here, composed side by side (each squeezed to half the width), top and
// bottom, or as a red/cyan anaglyph.
#pragma once

#include <array>

#include "viewer/camera.hpp"
#include "viewer/detail/fullscreen_triangle.hpp"
#include "viewer/detail/gl.hpp"
#include "viewer/detail/gl_program.hpp"
#include "viewer/render_settings.hpp"

namespace viper::viewer::detail {

// Eye 0 (left) or 1 (right): parallel cameras, eye and target moved together along the camera's
// right, RenderSettings::eye_separation apart (0: 1/30 of the camera distance).
Camera eye_camera(const Camera& camera, const RenderSettings& settings, int eye);

class StereoComposer {
  public:
    StereoComposer() = default;
    ~StereoComposer();
    StereoComposer(const StereoComposer&) = delete;
    StereoComposer& operator=(const StereoComposer&) = delete;

    // The eye images' size; reallocates only when it changed.
    void resize(int width, int height);
    // Copies the image of `framebuffer` aside as `eye`'s.
    void keep(int eye, GLuint framebuffer);
    // Draws both eyes into `framebuffer` as `mode` (not StereoMode::Off).
    void compose(StereoMode mode, GLuint framebuffer);

  private:
    Program program_{"stereo composition",
                     {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "stereo.frag"}}};
    FullscreenTriangle triangle_;
    std::array<GLuint, 2> eyes_{};  // the left and right eye images
    int width_ = 0, height_ = 0;
};

}  // namespace viper::viewer::detail
