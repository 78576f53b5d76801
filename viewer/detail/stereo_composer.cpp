#include "viewer/detail/stereo_composer.hpp"

#include <glm/glm.hpp>

#include "viewer/detail/gl_textures.hpp"

namespace viper::viewer::detail {

Camera eye_camera(const Camera& camera, const RenderSettings& settings, int eye) {
    const float separation =
        settings.eye_separation > 0.f ? settings.eye_separation : camera.distance / 30.f;
    const glm::vec3 forward = camera_forward(camera);
    const glm::vec3 side = glm::normalize(glm::cross(forward, glm::vec3(0.f, 1.f, 0.f)));
    Camera moved = camera;
    moved.target += (eye == 0 ? -0.5f : 0.5f) * separation * side;
    return moved;
}

StereoComposer::~StereoComposer() {
    glDeleteTextures(2, eyes_.data());
}

void StereoComposer::resize(int width, int height) {
    if (width_ == width && height_ == height)
        return;
    glDeleteTextures(2, eyes_.data());
    for (auto& eye : eyes_) {
        // Linear: side by side and top and bottom squeeze each eye to half the image.
        eye = make_texture(GL_RGBA8, width, height, GL_RGBA, GL_UNSIGNED_BYTE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    width_ = width;
    height_ = height;
}

void StereoComposer::keep(int eye, GLuint framebuffer) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glBindTexture(GL_TEXTURE_2D, eyes_[std::size_t(eye)]);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, width_, height_);
}

void StereoComposer::compose(StereoMode mode, GLuint framebuffer) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    program_.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, eyes_[0]);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, eyes_[1]);
    program_.set("left_eye", 0);
    program_.set("right_eye", 1);
    program_.set("mode", mode == StereoMode::SideBySide  ? 1
                         : mode == StereoMode::TopBottom ? 2
                                                         : 3);
    triangle_.draw();
    glBindVertexArray(0);
    glActiveTexture(GL_TEXTURE0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace viper::viewer::detail
