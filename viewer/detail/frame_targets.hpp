// frame_targets.hpp — what the Renderer's passes draw into: the G-buffer (thesis §4.2) and the
// image, the screen effects' buffers, and the shadow maps of the two lights with their pass.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "viewer/camera.hpp"
#include "viewer/detail/body_batches.hpp"
#include "viewer/detail/gl.hpp"
#include "viewer/render_settings.hpp"

namespace viper::viewer::detail {

// The G-buffer and the image it is composed into; both share one depth texture so the
// transparent planes are depth tested against the ray-cast surfaces. Sized per frame.
struct FrameTargets {
    int width = 0, height = 0;
    GLuint gbuffer = 0, position = 0, normal = 0, surface = 0, depth = 0;
    GLuint image = 0, colour = 0;
    // Ambient occlusion: raw, blurred horizontally, blurred both ways.
    std::array<GLuint, 3> occlusion{}, occlusion_target{};
    // Selection: depth of the selected objects alone; halo raw, blurred once, blurred twice.
    GLuint selection_depth = 0, selection_target = 0;
    std::array<GLuint, 3> halo{}, halo_target{};

    FrameTargets() = default;
    ~FrameTargets() { release(); }
    FrameTargets(const FrameTargets&) = delete;
    FrameTargets& operator=(const FrameTargets&) = delete;

    void resize(int w, int h);  // reallocates only when the size changed
    void release();
};

// Shadows are cast where the effect is on and there is a light.
bool shadows_on(const RenderSettings& settings);

// One depth map per light, aimed orthographically along the light over the scene box.
class ShadowMaps {
  public:
    ShadowMaps() = default;
    ~ShadowMaps() { release(); }
    ShadowMaps(const ShadowMaps&) = delete;
    ShadowMaps& operator=(const ShadowMaps&) = delete;

    // Where shadows are on: the same impostors, depth only, seen from each light over `box`
    // widened by the largest radius. Returns the matrices from world space to each map's
    // [0, 1]³ (the identity for a map not drawn).
    std::array<glm::mat4, 2> render(BodyBatches& bodies, const RenderSettings& settings,
                                    const SceneBox& box);
    // A map's texel in world units (the shadow lookup's normal offset against acne).
    float texel(const SceneBox& box, float max_radius) const;
    // Light i's depth map, 0 before the first shadows.
    GLuint depth(int i) const { return size_ ? depth_[std::size_t(i)] : 0; }

  private:
    void resize(int size);
    void release();

    int size_ = 0;
    std::array<GLuint, 2> framebuffer_{}, depth_{};
};

}  // namespace viper::viewer::detail
