#include "viewer/detail/screen_effects.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "viewer/detail/gl_textures.hpp"

namespace viper::viewer::detail {

// The SSAO kernel (16 points in the unit hemisphere z > 0, scaled toward the centre so near
// occluders count more) and a 4 × 4 texture of random rotations — the thesis's answer to random
// numbers on the GPU (§4.4); fixed seed, so frames are reproducible.
ScreenEffects::ScreenEffects() {
    std::uint32_t state = 12345u;
    const auto uniform = [&state] {
        state = state * 1664525u + 1013904223u;  // LCG (Numerical Recipes)
        return float(state >> 8) / float(1u << 24);
    };
    for (std::size_t i = 0; i < kernel_.size(); ++i) {
        glm::vec3 v{uniform() * 2.f - 1.f, uniform() * 2.f - 1.f, uniform()};
        v = glm::normalize(v + glm::vec3(0.f, 0.f, 0.05f)) * uniform();
        const float scale = float(i) / float(kernel_.size());
        kernel_[i] = v * (0.1f + 0.9f * scale * scale);
    }
    std::array<float, 16 * 4> texels{};
    for (std::size_t i = 0; i < 16; ++i) {
        const float angle = 6.2831853f * uniform();
        texels[i * 4] = std::cos(angle);
        texels[i * 4 + 1] = std::sin(angle);
    }
    noise_ = make_texture(GL_RGBA16F, 4, 4, GL_RGBA, GL_FLOAT);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_FLOAT, texels.data());
}

ScreenEffects::~ScreenEffects() {
    glDeleteTextures(1, &noise_);
}

void ScreenEffects::ambient_occlusion(const FrameTargets& targets, const View& view,
                                      const RenderSettings& settings, float max_radius) {
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.occlusion_target[0]);
    glViewport(0, 0, targets.width, targets.height);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, targets.position);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, targets.normal);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, noise_);
    ssao_.use();
    ssao_.set("g_position", 0);
    ssao_.set("g_normal", 1);
    ssao_.set("noise", 2);
    ssao_.set("kernel", kernel_.data(), int(kernel_.size()));
    ssao_.set("view_projection", view.view_projection);
    ssao_.set("eye_position", view.eye);
    const float radius = settings.ssao_radius > 0.f ? settings.ssao_radius
                         : max_radius > 0.f         ? max_radius
                                                    : settings.default_radius;
    ssao_.set("radius", radius);
    ssao_.set("image_size", glm::vec2(targets.width, targets.height));
    triangle_.draw();
    separable_blur(targets.occlusion, targets.occlusion_target);
}

void ScreenEffects::selection_halo(const FrameTargets& targets, BodyBatches& bodies,
                                   const View& view, const RenderSettings& settings) {
    glBindFramebuffer(GL_FRAMEBUFFER, targets.selection_target);
    glViewport(0, 0, targets.width, targets.height);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    bodies.draw_selected(view, settings);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.halo_target[0]);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, targets.depth);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, targets.selection_depth);
    halo_.use();
    halo_.set("scene_depth", 0);
    halo_.set("selection_depth", 1);
    const int radius = std::max(1, settings.halo_radius);
    halo_.set("search_radius", radius);
    halo_.set("search_step", std::max(1, radius / 6));
    triangle_.draw();
    separable_blur(targets.halo, targets.halo_target);
}

void ScreenEffects::separable_blur(const std::array<GLuint, 3>& textures,
                                   const std::array<GLuint, 3>& framebuffers) {
    blur_.use();
    blur_.set("source", 0);
    glActiveTexture(GL_TEXTURE0);
    const GLint direction = glGetUniformLocation(blur_.id(), "direction");
    for (std::size_t pass = 1; pass <= 2; ++pass) {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffers[pass]);
        glBindTexture(GL_TEXTURE_2D, textures[pass - 1]);
        glUniform2i(direction, pass == 1 ? 1 : 0, pass == 1 ? 0 : 1);
        triangle_.draw();
    }
}

}  // namespace viper::viewer::detail
