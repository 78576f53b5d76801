// screen_effects.hpp — the screen-space effects between the G-buffer and the lighting pass
// (thesis §4.4): ambient occlusion and the selection halo, each smoothed by the same separable
// blur. Their results are FrameTargets::occlusion[2] and ::halo[2], read by lighting.frag.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "viewer/detail/body_batches.hpp"
#include "viewer/detail/frame_targets.hpp"
#include "viewer/detail/fullscreen_triangle.hpp"
#include "viewer/detail/gl.hpp"
#include "viewer/detail/gl_program.hpp"
#include "viewer/render_settings.hpp"

namespace viper::viewer::detail {

class ScreenEffects {
  public:
    ScreenEffects();  // the SSAO kernel and its rotations (fixed seed: reproducible frames)
    ~ScreenEffects();
    ScreenEffects(const ScreenEffects&) = delete;
    ScreenEffects& operator=(const ScreenEffects&) = delete;

    // SSAO: 16 hemisphere samples around each pixel's normal, compared with the surface stored
    // where they project, within RenderSettings::ssao_radius (0: the largest body radius, else
    // default_radius); into occlusion[0], blurred into [1] and [2].
    void ambient_occlusion(const FrameTargets& targets, const View& view,
                           const RenderSettings& settings, float max_radius);
    // The selected bodies' depth alone, then per pixel the distance to the nearest selected
    // pixel not behind the scene (the halo's shell, figure 18); into halo[0], blurred.
    void selection_halo(const FrameTargets& targets, BodyBatches& bodies, const View& view,
                        const RenderSettings& settings);

  private:
    // The 9-tap Gaussian of textures[0]: horizontally into textures[1] (framebuffers[1]), then
    // vertically into textures[2] (framebuffers[2]).
    void separable_blur(const std::array<GLuint, 3>& textures,
                        const std::array<GLuint, 3>& framebuffers);

    Program ssao_{"ambient occlusion",
                  {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "ssao.frag"}}};
    Program blur_{"separable blur",
                  {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "blur.frag"}}};
    Program halo_{"selection halo",
                  {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "halo.frag"}}};
    FullscreenTriangle triangle_;
    std::array<glm::vec3, 16> kernel_{};
    GLuint noise_ = 0;  // 4 × 4 random rotations about the normal
};

}  // namespace viper::viewer::detail
